schema: effect/1
kind: post
description: Bloom step 1 - keep pixels whose luminance exceeds the threshold.
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: shaders/post/bloom_threshold.frag
  compute: shaders/post/bloom_threshold.comp
state: {cull: none, depth_test: off, depth_write: false}
parameters:
  threshold:  {type: float, default: 1.0, range: [0.0, 100.0], ui: drag}
  sceneColor: {type: texture2d, default: black}
