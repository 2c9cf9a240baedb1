schema: effect/1
kind: post
description: Tests - a compile-time switch whose value 1 does not compile (edit-time variant builds).
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: tests/data/shaders/switch.frag
parameters:
  broken: {type: bool, default: false, define: BROKEN}
  gain: {type: float, default: 1.0}
