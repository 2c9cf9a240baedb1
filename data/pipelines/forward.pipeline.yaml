schema: pipeline/1
description: Shadow maps, opaque then transparent scene queues into an HDR target, tone mapping to 8-bit.
targets:
  hdr: {format: rgba16f, scale: 1.0, depth: true}
  scene_depth: {format: depth, scale: 1.0}
  ldr: {format: rgba8, scale: 1.0}
passes:
  - {type: shadows, name: shadows}
  - {type: scene, name: opaque, queue: opaque, target: hdr, clear: [0.46, 0.62, 0.80, 1.0]}
  - {type: copy, name: copy depth, from: hdr, target: scene_depth}
  - {type: scene, name: transparent, queue: transparent, target: hdr}
  - type: post
    name: tonemap
    effect: data/effects/tonemap.effect.yaml
    inputs: {sceneColor: hdr}
    output: ldr
    parameters: {exposure: 1.0}
  - {type: ui, name: ui}
output: ldr
