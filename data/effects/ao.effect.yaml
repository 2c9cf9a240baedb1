schema: effect/1
kind: post
description: >
  Ambient occlusion from depth, by horizons in the GTAO form (shaders/post/ao.glsl): the cosine-weighted share of
  the hemisphere that the depth buffer leaves open within `radius` metres, as a factor in a target the next pass multiplies the
  scene by. Fragment and compute forms.
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: shaders/post/ao.frag
  compute: shaders/post/ao.comp
state: {cull: none, depth_test: off, depth_write: false}
parameters:
  radius:          {type: float, default: 1.0, range: [0.01, 100.0], ui: drag, description: "metres: occluders farther than this do not count"}
  strength:        {type: float, default: 1.0, range: [0.0, 1.0], ui: slider, description: "0 none, 1 the full occlusion"}
  directions:      {type: int, default: 4, range: [1, 32], description: "slices through the view vector, each walked both ways"}
  steps:           {type: int, default: 8, range: [1, 32], description: "taps each way along a slice"}
  bias:            {type: float, default: 0.03, range: [0.0, 0.5], description: "radians of horizon above the tangent plane that count as open (depth precision on flat ground)"}
  maxRadiusPixels: {type: float, default: 64.0, range: [1.0, 512.0]}
  sceneDepth:      {type: texture2d, default: white}
