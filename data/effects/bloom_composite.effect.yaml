schema: effect/1
kind: post
description: Bloom last step - add the bloom over the scene.
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: shaders/post/bloom_composite.frag
  compute: shaders/post/bloom_composite.comp
state: {cull: none, depth_test: off, depth_write: false}
parameters:
  intensity:  {type: float, default: 0.6, range: [0.0, 10.0]}
  sceneColor: {type: texture2d, default: black}
  bloom:      {type: texture2d, default: black}
