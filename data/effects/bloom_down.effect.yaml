schema: effect/1
kind: post
description: Bloom fast path - downsample one level of the chain (4x4 box).
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: shaders/post/bloom_down.frag
  compute: shaders/post/bloom_down.comp
state: {cull: none, depth_test: off, depth_write: false}
parameters:
  source: {type: texture2d, default: black}
