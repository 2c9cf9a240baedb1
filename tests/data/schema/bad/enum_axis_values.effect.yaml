# an enum axis without values: at the axis
schema: effect/1
stages: {vertex: shaders/surface/lit.vert, fragment: shaders/surface/lit.frag}
axes:
  QUALITY: {type: enum}
