schema: effect/1
description: >
  Heightmap terrain on quad patches, displaced in the evaluation stage, lit diffusely with shadows; tiling detail
  by slope and height (grass and sand from above, rock triplanar on steep slopes, with a detail normal), fading
  with distance.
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
  tessMode:       {type: int, default: 1, range: [0, 1], description: "0 distance (the seed's), 1 screen-space edge length (the default: distance mode makes sub-pixel triangles in a small or distant view)"}
  tessEdgePixels: {type: float, default: 12.0, range: [1.0, 256.0], description: "screen-space mode: the wanted edge length in pixels (factors within tessDistances.zw)"}
  debugView:      {type: int, default: 0, range: [0, 2], ui: hidden, description: "1 writes the normal instead of the colour; 2 the rock and sand weights and the detail's fade (with detail on)"}
  detail:         {type: bool, default: true, define: TERRAIN_DETAIL, description: "the tiling detail (compiled out when off: the low quality preset)"}
  detailScale:    {type: float, default: 3.0, range: [0.05, 1000.0], ui: drag, description: "metres one repeat of the detail textures covers"}
  detailStrength: {type: float, default: 1.0, range: [0.0, 1.0], ui: slider}
  detailFade:     {type: vec2, default: [20.0, 60.0], range: [[0, 100000], [0, 100000]], description: "metres from the camera: full detail to x, none from y"}
  rockSlope:      {type: vec2, default: [0.85, 0.7], range: [[0, 1], [0, 1]], description: "normal's y: rock begins below x, is full below y"}
  sandLevel:      {type: vec2, default: [0.5, 0.54], range: [[0, 1], [0, 1]], description: "the height map's value (0..1, whatever the amplitude): sand detail below x, grass from y (the island's colour map turns green at 0.52)"}
  smoothing:      {type: bool, default: false, description: "Gaussian smoothing of the heightmap, computed once into a texture"}
  smoothRadius:   {type: int, default: 2, range: [0, 8], description: "smoothing kernel radius in texels"}
  smoothPerSample: {type: bool, default: false, define: SMOOTH_PER_SAMPLE, description: "the seed's method: smooth per vertex and pixel (slow; for comparison)"}
  heightMap:      {type: texture2d, default: black, sampler: {filter: linear, wrap: clamp}, smoothing: {enabled: smoothing, radius: smoothRadius}}
  colorMap:       {type: texture2d, default: white, srgb: true, sampler: {filter: trilinear, wrap: clamp}}
  detailMap:      {type: texture2d, default: data/textures/terrain_detail.png, sampler: {filter: trilinear, wrap: repeat}, used_when: detail}
  detailNormalMap: {type: texture2d, default: data/textures/terrain_detail_normal.png, sampler: {filter: trilinear, wrap: repeat}, used_when: detail}
