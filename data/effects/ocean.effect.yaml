schema: effect/1
description: >
  Gerstner-wave ocean (any number of waves from 1 to 8), exact normals, specular, crest foam, and alpha from
  the water thickness behind the surface (read from the opaque scene's depth) and from wave height.
animated: true
stages:
  vertex: shaders/ocean/ocean.vert
  tess_control: shaders/ocean/ocean.tesc
  tess_evaluation: shaders/ocean/ocean.tese
  fragment: shaders/ocean/ocean.frag
patch_vertices: 4
state: {cull: none, depth_test: less, depth_write: false, blend: alpha}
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
  debugView:     {type: int, default: 0, range: [0, 3], ui: hidden}
  tessDistances: {type: vec4, default: [5.0, 120.0, 1.0, 24.0]}
  tessMode:      {type: int, default: 0, range: [0, 1]}
  tessEdgePixels: {type: float, default: 16.0, range: [1.0, 256.0]}
  deepColor:     {type: color, default: [0.01, 0.07, 0.12], ui: color}
  shallowColor:  {type: color, default: [0.10, 0.35, 0.38], ui: color}
  foamColor:     {type: color, default: [0.9, 0.95, 1.0], ui: color}
  foamThreshold: {type: float, default: 0.25, range: [0.0, 1.0]}
  specularPower: {type: float, default: 200.0, range: [1.0, 2048.0]}
  specularStrength: {type: float, default: 1.5, range: [0.0, 10.0]}
  absorption:    {type: float, default: 0.6, range: [0.0, 10.0]}
  minAlpha:      {type: float, default: 0.2, range: [0.0, 1.0]}
  heightAlpha:   {type: float, default: 0.8, range: [0.0, 4.0]}
