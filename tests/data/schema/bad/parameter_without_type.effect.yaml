# a parameter without its type: at the parameter's mapping
schema: effect/1
stages: {vertex: shaders/surface/lit.vert, fragment: shaders/surface/lit.frag}
parameters:
  gain: {default: 1.0}
