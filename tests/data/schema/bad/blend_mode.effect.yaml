# an unknown blend mode: at the value
schema: effect/1
stages: {vertex: shaders/surface/lit.vert, fragment: shaders/surface/lit.frag}
state: {blend: addd}
