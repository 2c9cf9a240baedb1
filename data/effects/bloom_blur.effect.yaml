schema: effect/1
kind: post
description: Bloom reference (the seed's) - one direction of a separable Gaussian with blur size and blur skip.
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: shaders/post/bloom_blur.frag
  compute: shaders/post/bloom_blur.comp
state: {cull: none, depth_test: off, depth_write: false}
parameters:
  direction: {type: vec2, default: [1.0, 0.0], ui: hidden}
  radius:    {type: int, default: 16, range: [1, 64], description: "blur size: kernel radius in taps"}
  skip:      {type: int, default: 1, range: [1, 8], description: "blur skip: sample every k-th texel"}
  source:    {type: texture2d, default: black}
