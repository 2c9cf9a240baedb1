schema: effect/1
kind: post
description: Exposure, filmic curve and gamma from the HDR scene target to the 8-bit output (fragment and compute forms).
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: shaders/post/tonemap.frag
  compute: shaders/post/tonemap.comp
state: {cull: none, depth_test: off, depth_write: false}
parameters:
  exposure:   {type: float, default: 1.0, range: [0.0, 16.0]}
  gamma:      {type: float, default: 2.2, range: [1.0, 3.0]}
  sceneColor: {type: texture2d, default: black, sampler: {filter: linear, wrap: clamp}}
