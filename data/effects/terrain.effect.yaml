schema: effect/1
description: Heightmap terrain on quad patches, displaced in the evaluation stage, lit diffusely with shadows.
stages:
  vertex: shaders/terrain/terrain.vert
  tess_control: shaders/terrain/terrain.tesc
  tess_evaluation: shaders/terrain/terrain.tese
  fragment: shaders/terrain/terrain.frag
patch_vertices: 4
state: {cull: back, depth_test: less}
parameters:
  amplitude:      {type: float, default: 4.0, range: [0.0, 100.0], ui: drag, description: "height = (2h - 1) * amplitude"}
  heightOffset:   {type: float, default: 0.0, range: [-100.0, 100.0], ui: drag}
  terrainSize:    {type: vec2, default: [64.0, 64.0], range: [0.01, 1000000], description: "world size of the patch grid (for normals)"}
  tessDistances:  {type: vec4, default: [4.0, 80.0, 1.0, 32.0], range: [[0, 1000000], [0.001, 1000000], [1, 64], [1, 64]],
                   description: "min distance, max distance, min factor, max factor"}
  tessMode:       {type: int, default: 0, range: [0, 1], description: "0 distance (seed), 1 screen-space edge length"}
  tessEdgePixels: {type: float, default: 16.0, range: [1.0, 256.0]}
  debugView:      {type: int, default: 0, range: [0, 1], ui: hidden, description: "1 writes the normal instead of the colour"}
  smoothing:      {type: bool, default: false, description: "Gaussian smoothing of the heightmap, computed once into a texture"}
  smoothRadius:   {type: int, default: 2, range: [0, 8], description: "smoothing kernel radius in texels"}
  smoothPerSample: {type: bool, default: false, define: SMOOTH_PER_SAMPLE, description: "the seed's method: smooth per vertex and pixel (slow; for comparison)"}
  heightMap:      {type: texture2d, default: black, sampler: {filter: linear, wrap: clamp}, smoothing: {enabled: smoothing, radius: smoothRadius}}
  colorMap:       {type: texture2d, default: white, srgb: true, sampler: {filter: trilinear, wrap: clamp}}
