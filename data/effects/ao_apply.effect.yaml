schema: effect/1
kind: post
description: The ambient occlusion factor multiplied into the scene target (blend multiply), before the transparent queue.
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: shaders/post/ao_apply.frag
  compute: shaders/post/ao_apply.comp
state: {cull: none, depth_test: off, depth_write: false, blend: multiply}
parameters:
  occlusion: {type: texture2d, default: white}
