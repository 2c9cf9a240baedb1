# a descriptor test without a mesh: at the test
schema: effect/1
stages: {vertex: shaders/surface/lit.vert, fragment: shaders/surface/lit.frag}
tests:
  - {name: ball}
