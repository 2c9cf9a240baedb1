schema: effect/1
kind: post
description: >
  The scene's environment drawn as the background (shaders/post/sky.frag): a pipeline pass after the opaque
  queue, into the scene target with its depth, so it covers only what no object did. With a sky, the sun's
  disc too.
stages:
  vertex: shaders/engine/background.vert
  fragment: shaders/post/sky.frag
state: {cull: none, depth_test: lequal, depth_write: false}
parameters:
  intensity: {type: float, default: 1.0, range: [0.0, 16.0], description: "scales the background only (not the lighting)"}
