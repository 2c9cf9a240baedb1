schema: effect/1
kind: post
description: Tests - a synthetic HDR input for the post chain.
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: tests/data/shaders/post/pattern.frag
  compute: tests/data/shaders/post/pattern.comp
state: {cull: none, depth_test: off, depth_write: false}
parameters:
  brightPixel: {type: vec2, default: [160, 90]}
  brightValue: {type: float, default: 50.0}
  dimPixel:    {type: vec2, default: [520, 270]}
  dimValue:    {type: float, default: 0.9}
  background:  {type: float, default: 0.1}
  mode:        {type: int, default: 0}
