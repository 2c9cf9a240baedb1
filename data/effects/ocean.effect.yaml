schema: effect/1
description: >
  Gerstner-wave ocean (any number of waves from 1 to 8) with exact per-pixel normals: a dielectric that mirrors
  the environment by Fresnel, GGX glints from every light, foam where the waves bunch (the Jacobian of the
  displacement), and a body colour absorbed with the water's thickness behind the surface (read from the opaque
  scene's depth) - premultiplied, so the result does not depend on draw order. Drawn past the far plane
  (depth_clamp) on a grid whose cells grow outwards, it reaches the horizon.
animated: true
stages:
  vertex: shaders/ocean/ocean.vert
  tess_control: shaders/ocean/ocean.tesc
  tess_evaluation: shaders/ocean/ocean.tese
  fragment: shaders/ocean/ocean.frag
patch_vertices: 4
state: {cull: none, depth_test: lequal, depth_write: false, blend: premultiplied, depth_clamp: true}
passes:
  shadow: false   # the water receives shadows but casts none
parameters:
  waves:
    type: vec4
    array: 8
    description: "per wave: direction x, direction z, amplitude (m), wavelength (m); a wave with no direction is off"
    range: [[-1000, 1000], [-1000, 1000], [0, 100], [0.01, 100000]]
    default: [[1.0, 0.2, 0.35, 14.0], [0.6, 1.0, 0.2, 7.0], [-0.4, 0.8, 0.12, 4.0]]
  waveShapes:
    type: vec4
    array: 8
    description: "per wave: steepness Q, phase speed (m/s)"
    default: [[0.5, 2.0, 0, 0], [0.4, 1.5, 0, 0], [0.3, 1.1, 0, 0]]
  waveCount:     {type: int, default: 3, range: [1, 8]}
  normalMode:    {type: int, default: 0, range: [0, 1], description: "0 exact normal, 1 the seed's closed form"}
  debugView:     {type: int, default: 0, range: [0, 5], ui: hidden, description: "1 grid, 2 position, 3 normal, 4 Jacobian (unfiltered), 5 filtered normal + lost slope variance"}
  waveFade:      {type: vec2, default: [6.0, 12.0], range: [[0, 10000], [0, 10000]], description: "a wave's displacement fades out between these distances from the camera, in its wavelengths (0, 0: never)"}
  normalFilter:  {type: float, default: 1.0, range: [0.0, 4.0], description: "waves shorter than ~2 pixels (times this) leave the normal and widen the highlight instead (0: off)"}
  tessDistances: {type: vec4, default: [5.0, 120.0, 1.0, 24.0]}
  tessMode:      {type: int, default: 0, range: [0, 1]}
  tessEdgePixels: {type: float, default: 16.0, range: [1.0, 256.0]}
  deepColor:     {type: color, default: [0.01, 0.07, 0.12], ui: color}
  shallowColor:  {type: color, default: [0.10, 0.35, 0.38], ui: color}
  foamColor:     {type: color, default: [0.9, 0.95, 1.0], ui: color}
  foamJacobian:  {type: vec2, default: [0.84, 0.68], range: [[-1, 2], [-1, 2]], description: "foam starts where the Jacobian of the displacement falls below x and is full below y"}
  roughness:     {type: float, default: 0.2, range: [0.0, 1.0], ui: slider, description: "perceptual roughness of still water (GGX alpha = roughness^2)"}
  specularStrength: {type: float, default: 1.0, range: [0.0, 10.0], description: "scales the lights' glints (1: physical)"}
  absorption:    {type: float, default: 0.6, range: [0.0, 10.0]}
  minAlpha:      {type: float, default: 0.2, range: [0.0, 1.0]}
  heightAlpha:   {type: float, default: 0.8, range: [0.0, 4.0]}
