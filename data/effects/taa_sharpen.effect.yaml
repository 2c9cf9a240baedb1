schema: effect/1
kind: post
description: >
  Temporal anti-aliasing, the sharpening step after the resolve (shaders/post/taa_sharpen.glsl): an unsharp mask of
  strength `sharpness` on the image later passes read; the history keeps the unsharpened resolve.
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: shaders/post/taa_sharpen.frag
  compute: shaders/post/taa_sharpen.comp
state: {cull: none, depth_test: off, depth_write: false}
parameters:
  sharpness:  {type: float, default: 0.1, range: [0.0, 1.0], description: "how much of the difference from the neighbours' mean is added back"}
  encode:     {type: float, default: 0.0, range: [0.0, 1.0], description: "1: write sRGB-encoded (after a resolve of the tone-mapped image)"}
  sceneColor: {type: texture2d, default: black, sampler: {filter: nearest, wrap: clamp}}
