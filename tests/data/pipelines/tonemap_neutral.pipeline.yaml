schema: pipeline/1
description: The environment as background, tone mapped with TONEMAP neutral at exposure 1 without dither (tests/gl/tonemap_test.cpp).
post_form: fragment
targets:
  hdr: {format: rgba16f, scale: 1.0, depth: true}
  ldr: {format: rgba8, scale: 1.0}
passes:
  - {type: scene, name: opaque, queue: opaque, target: hdr, clear: [0.0, 0.0, 0.0, 1.0]}
  - {type: post, name: sky, effect: data/effects/sky.effect.yaml, output: hdr}
  - type: post
    name: tonemap
    effect: data/effects/tonemap.effect.yaml
    inputs: {sceneColor: hdr}
    output: ldr
    parameters: {ev100: -0.263034406, dither: 0.0}
    axes: {TONEMAP: neutral}
output: ldr
