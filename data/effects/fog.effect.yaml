schema: effect/1
kind: post
description: >
  Height fog lit by the environment (the scene's environment.fog; shaders/include/tessera/fog.glsl) over the
  opaque scene, from its depth; transparent effects that fog themselves (the ocean, blended PBR) are drawn after it.
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: shaders/post/fog.frag
  compute: shaders/post/fog.comp
state: {cull: none, depth_test: off, depth_write: false, blend: premultiplied}
parameters:
  sceneDepth: {type: texture2d, default: white}
