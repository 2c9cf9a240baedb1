schema: effect/1
kind: post
description: Tests - a fragment stage that still declares `uniform Material` by hand (an error, at its line).
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: tests/data/shaders/handwritten_block.frag
parameters:
  tint: {type: vec4, default: [1, 1, 1, 1]}
