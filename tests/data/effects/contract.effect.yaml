schema: effect/1
kind: post
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: tests/data/shaders/contract.frag
parameters:
  tint: {type: vec4, default: [1, 1, 1, 1]}
  strength: {type: float, default: 1.0}
  colorMap: {type: texture2d}
  unusedMap: {type: texture2d}
