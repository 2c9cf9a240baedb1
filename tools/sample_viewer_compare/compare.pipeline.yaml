schema: pipeline/1
description: >
  tools/sample_viewer_compare: opaque then transparent queues into HDR, the environment as background,
  Khronos PBR Neutral at exposure 1 (EV100 log2(1/1.2): radiance 1 exposes to 1), no dither, no bloom,
  no depth of field, no shadow maps (the Khronos viewer renders none), no UI.
post_form: fragment
targets:
  hdr: {format: rgba16f, scale: 1.0, depth: true}
  ldr: {format: rgba8, scale: 1.0}
  scene_color: {format: rgba16f, scale: 1.0, mips: 12}
passes:
  - {type: scene, name: opaque, queue: opaque, target: hdr, clear: [0.0, 0.0, 0.0, 1.0]}
  - {type: post, name: sky, effect: data/effects/sky.effect.yaml, output: hdr}
  - {type: copy, name: copy colour, from: hdr, target: scene_color}
  - {type: scene, name: transparent, queue: transparent, target: hdr}
  - type: post
    name: tonemap
    effect: data/effects/tonemap.effect.yaml
    inputs: {sceneColor: hdr}
    output: ldr
    parameters: {ev100: -0.263034406, dither: 0.0}
    axes: {TONEMAP: neutral}
output: ldr
