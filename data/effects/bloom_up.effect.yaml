schema: effect/1
kind: post
description: Bloom fast path - upsample a level (tent) and blend it into the one above.
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: shaders/post/bloom_up.frag
  compute: shaders/post/bloom_up.comp
state: {cull: none, depth_test: off, depth_write: false}
parameters:
  spread:  {type: float, default: 0.65, range: [0.0, 1.0], description: "share of the wider levels"}
  base:    {type: texture2d, default: black}
  smaller: {type: texture2d, default: black}
