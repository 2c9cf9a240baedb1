schema: pipeline/1
description: Tests - the opaque scene into a float target, its depth copied, and the ambient occlusion factor alone as the output.
targets:
  hdr: {format: rgba32f, depth: true}
  scene_depth: {format: depth}
  ao: {format: rgba32f}
passes:
  - {type: scene, queue: opaque, target: hdr, clear: [0, 0, 0, 0]}
  - {type: copy, name: copy depth, from: hdr, target: scene_depth}
  - {type: post, name: ambient occlusion, effect: data/effects/ao.effect.yaml, inputs: {sceneDepth: scene_depth}, output: ao}
output: ao
