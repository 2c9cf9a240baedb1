schema: effect/1
description: Every section an effect may have.
stages: {vertex: shaders/surface/lit.vert, fragment: shaders/surface/lit.frag}
defines: {QUALITY: 2, FAST: true, NAME: fancy}
state: {cull: back, depth_test: lequal, depth_write: true, blend: alpha, polygon_offset: [1, 2], wireframe: false}
parameters:
  gain: {type: float, default: 0.5, range: [0, 1], ui: slider, description: "how much"}
  count: {type: int, default: 2, define: COUNT}
  flag: {type: bool, default: true}
  tint: {type: color, default: [1, 0.5, 0]}
  waves: {type: vec4, array: 2, default: [[1, 0, 0, 1], [0, 1, 0, 1]]}
  albedo: {type: texture2d, default: white, srgb: true, sampler: {filter: nearest, wrap: mirror, anisotropy: 4}}
passes:
  shadow: {defines: {SOFT: 1}, state: {cull: none}}
  shadow_cube_face: false
axes:
  COUNT: {type: int, range: [1, 3], default: 2}
  STYLE: {type: enum, values: [plain, fancy]}
  SMOOTH: {type: bool, default: true}
variant_budget: 12
tests:
  - {name: ball, mesh: {type: sphere, radius: 1}, camera: {position: [0, 0, 3], target: [0, 0, 0]}, parameters: {gain: 0.25}, size: [32, 32], tolerance: 2, min_matching: 0.99}
