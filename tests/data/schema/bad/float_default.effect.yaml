# a float parameter with a text default: at the default
schema: effect/1
stages: {vertex: shaders/surface/lit.vert, fragment: shaders/surface/lit.frag}
parameters:
  gain: {type: float, default: high}
