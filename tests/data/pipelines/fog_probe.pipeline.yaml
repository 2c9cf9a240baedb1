schema: pipeline/1
description: Tests - the opaque scene into a float target, its depth copied, then the height fog pass over it (as the forward pipeline has them), so fogged pixels can be compared in linear values.
switches: {fog: true}
targets:
  hdr: {format: rgba32f, depth: true}
  scene_depth: {format: depth}
passes:
  - {type: scene, queue: opaque, target: hdr, clear: [0, 0, 0, 0]}
  - {type: copy, from: hdr, target: scene_depth}
  - {type: post, name: fog, effect: data/effects/fog.effect.yaml, inputs: {sceneDepth: scene_depth}, output: hdr, enabled_if: fog}
output: hdr
