schema: pipeline/1
description: The seed's post processing for comparison - separable Gaussian bloom with blur size and skip, 9-layer depth of field.
post_form: auto
switches: {bloom: true, dof: true}
targets:
  hdr: {format: rgba16f, scale: 1.0, depth: true}
  scene_depth: {format: depth, scale: 1.0}
  scene_color: {format: rgba16f, scale: 1.0, mips: 12}  # transmission's view of the opaque scene (forward.pipeline.yaml)
  bright: {format: rgba16f, scale: 1.0}
  blur_h: {format: rgba16f, scale: 1.0}
  blur_v: {format: rgba16f, scale: 1.0}
  bloomed: {format: rgba16f, scale: 1.0}
  dof: {format: rgba16f, scale: 1.0}
  ldr: {format: rgba8, scale: 1.0}
passes:
  - {type: shadows, name: shadows}
  - {type: scene, name: opaque, queue: opaque, target: hdr, clear: [0.46, 0.62, 0.80, 1.0]}
  - {type: post, name: sky, effect: data/effects/sky.effect.yaml, output: hdr}
  - {type: copy, name: copy depth, from: hdr, target: scene_depth}
  - {type: copy, name: copy colour, from: hdr, target: scene_color}
  - {type: scene, name: transparent, queue: transparent, target: hdr}
  - type: post
    name: bloom threshold
    effect: data/effects/bloom_threshold.effect.yaml
    inputs: {sceneColor: hdr}
    output: bright
    parameters: {threshold: 1.0}
    enabled_if: bloom
  - type: post
    name: bloom blur horizontal
    effect: data/effects/bloom_blur.effect.yaml
    inputs: {source: bright}
    output: blur_h
    parameters: {direction: [1, 0], radius: 16, skip: 1}
    enabled_if: bloom
  - type: post
    name: bloom blur vertical
    effect: data/effects/bloom_blur.effect.yaml
    inputs: {source: blur_h}
    output: blur_v
    parameters: {direction: [0, 1], radius: 16, skip: 1}
    enabled_if: bloom
  - type: post
    name: bloom composite
    effect: data/effects/bloom_composite.effect.yaml
    inputs: {sceneColor: hdr, bloom: blur_v}
    output: bloomed
    parameters: {intensity: 0.6}
    enabled_if: bloom
    bypass: sceneColor
  - type: post
    name: depth of field
    effect: data/effects/dof_layered.effect.yaml
    inputs: {sceneColor: bloomed, sceneDepth: hdr.depth}
    output: dof
    enabled_if: dof
    bypass: sceneColor
  - type: post
    name: tonemap
    effect: data/effects/tonemap.effect.yaml
    inputs: {sceneColor: dof}
    output: ldr
    parameters: {ev100: -0.263}  # EV100 log2(1 / 1.2): radiance 1 exposes to 1
    axes: {TONEMAP: aces}        # or neutral (Khronos PBR Neutral), agx
  - {type: ui, name: ui}
output: ldr
