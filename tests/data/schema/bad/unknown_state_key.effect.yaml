# a misspelt state key: at the key
schema: effect/1
stages: {vertex: shaders/surface/lit.vert, fragment: shaders/surface/lit.frag}
state: {cul: back}
