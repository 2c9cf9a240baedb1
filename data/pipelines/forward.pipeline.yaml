schema: pipeline/1
description: Shadow maps, opaque queue into HDR with 4x MSAA, ambient occlusion, height fog, transparent queue, temporal anti-aliasing (a switch, off by default), fast bloom (mip chain), gather depth of field, tone mapping, FXAA (a switch, off by default).
post_form: auto
switches: {bloom: true, dof: true, fxaa: false, ao: true, fog: true, deferred: false, taa: false}
# `taa`: temporal anti-aliasing. The camera is jittered while it is on (`jitter_if`), and the resolve after tone mapping
# blends each frame's display image into the history in linear light (what a supersampled frame would show: resolving the
# HDR image before tone mapping measured 3-4 dB worse). Every pass before it (AO, fog, the water, bloom, depth of field,
# tone mapping) works on the jittered frame and its depth; FXAA and the UI after it see the resolved image. It wants a
# single-sample `hdr` (the presets that turn it on set one).
jitter_if: taa
# `deferred`: the opaque queue's PBR materials write a G-buffer and are lit in a compute pass (issue #17); it needs the
# single-sample `hdr` of the presets below (with 4 samples the opaque pass stays forward and the lighting pass is skipped).
# `low`: what the game picks on a software renderer (llvmpipe): no MSAA, no depth of field, no ambient occlusion, no terrain
# detail, and the terrain tessellated to 16-pixel edges on screen instead of by distance (docs/benchmarks.md has the frame times).
quality:
  # `medium`: FXAA instead of MSAA, for GPUs with little raster hardware (MSAA 4x costs the temple 2.9 of 6.7 ms on an H100).
  medium:
    samples: {hdr: 1}
    switches: {fxaa: true}
  # `taa`: temporal anti-aliasing instead of MSAA (tests/gl/temporal_aa_test.cpp: a still view's edges 34.8 dB from a
  # 16-sample supersampled frame against MSAA 4x's 26.9 dB on llvmpipe); `high` keeps MSAA until it is timed on the device.
  taa:
    samples: {hdr: 1}
    switches: {taa: true}
  low:
    samples: {hdr: 1}
    switches: {dof: false, ao: false}
    # Levels of detail: a mesh drawn at its coarsest level whose error stays within a pixel (4000 generated objects on
    # llvmpipe at 160x90: 79 -> 40 ms); the other presets draw meshes whole, as the goldens were made.
    lod_pixel_error: 1.0
    effects:
      data/effects/terrain.effect.yaml: {tessMode: 1, tessEdgePixels: 16, detail: 0}
      data/effects/ocean.effect.yaml: {tessDistances: [6.0, 90.0, 1.0, 10.0], waveCount: 3}
targets:
  hdr: {format: rgba16f, scale: 1.0, depth: true, samples: 4}
  scene_depth: {format: depth, scale: 1.0}
  # The opaque scene's colour with its mip chain, which transmissive materials refract (KHR_materials_transmission);
  # the copy into it runs only while a shown object's program reads it.
  scene_color: {format: rgba16f, scale: 1.0, mips: 12}
  # The G-buffer (shaders/include/tessera/gbuffer.glsl): base colour + metallic, normal + roughness, receiver normal + occlusion + flag.
  gbuffer0: {format: rgba16f, scale: 1.0}
  gbuffer1: {format: rgba16f, scale: 1.0}
  gbuffer2: {format: rgba16f, scale: 1.0}
  ao: {format: rgba8, scale: 1.0}
  # Temporal anti-aliasing: the resolve in linear light (alpha: each pixel's view depth), the last frame's resolve, and
  # the sharpened image, encoded for the display like ldr.
  taa: {format: rgba16f, scale: 1.0}
  # Objects that moved since the last frame: their screen motion, and their depth (the motion pass).
  motion: {format: rgba16f, depth: true}
  taa_history: {format: rgba16f, scale: 1.0}
  resolved: {format: rgba8, scale: 1.0}
  bright: {format: rgba16f, scale: 1.0}
  down1: {format: rgba16f, scale: 0.5}
  down2: {format: rgba16f, scale: 0.25}
  down3: {format: rgba16f, scale: 0.125}
  down4: {format: rgba16f, scale: 0.0625}
  down5: {format: rgba16f, scale: 0.03125}
  up1: {format: rgba16f, scale: 0.5}
  up2: {format: rgba16f, scale: 0.25}
  up3: {format: rgba16f, scale: 0.125}
  up4: {format: rgba16f, scale: 0.0625}
  bloomed: {format: rgba16f, scale: 1.0}
  dof_half: {format: rgba16f, scale: 0.5}
  dof: {format: rgba16f, scale: 1.0}
  ldr: {format: rgba8, scale: 1.0}
  aa: {format: rgba8, scale: 1.0}
passes:
  - {type: shadows, name: shadows}
  - {type: scene, name: opaque, queue: opaque, target: hdr, clear: [0.46, 0.62, 0.80, 1.0], gbuffer: [gbuffer0, gbuffer1, gbuffer2], gbuffer_if: deferred}
  - type: post
    name: deferred lighting
    effect: data/effects/deferred_lighting.effect.yaml
    inputs: {sceneColor: hdr, sceneDepth: hdr.depth, gbuffer0: gbuffer0, gbuffer1: gbuffer1, gbuffer2: gbuffer2}
    output: hdr
    enabled_if: deferred
    form: compute
  - {type: post, name: sky, effect: data/effects/sky.effect.yaml, output: hdr}
  - {type: copy, name: copy depth, from: hdr, target: scene_depth}
  # Ambient occlusion of the opaque scene (not the water drawn after it), multiplied into hdr.
  - {type: post, name: ambient occlusion, effect: data/effects/ao.effect.yaml, inputs: {sceneDepth: scene_depth}, output: ao, enabled_if: ao}
  - {type: post, name: apply ambient occlusion, effect: data/effects/ao_apply.effect.yaml, inputs: {occlusion: ao}, output: hdr, enabled_if: ao}
  # The scene's height fog (environment.fog) over the opaque scene; the water and blended materials fog themselves.
  - {type: post, name: fog, effect: data/effects/fog.effect.yaml, inputs: {sceneDepth: scene_depth}, output: hdr, enabled_if: fog}
  - {type: copy, name: copy colour, from: hdr, target: scene_color}
  - {type: scene, name: transparent, queue: transparent, target: hdr}
  # What moved on its own since the last frame, for the resolve (the camera's motion it finds from the depth).
  - {type: scene, name: motion, queue: opaque, target: motion, clear: [0, 0, 0, 0], motion: true, enabled_if: taa}
  - type: post
    name: bloom threshold
    effect: data/effects/bloom_threshold.effect.yaml
    inputs: {sceneColor: hdr}
    output: bright
    parameters: {threshold: 1.0}
    enabled_if: bloom
  - type: post
    name: bloom down 1
    effect: data/effects/bloom_down.effect.yaml
    inputs: {source: bright}
    output: down1
    enabled_if: bloom
  - type: post
    name: bloom down 2
    effect: data/effects/bloom_down.effect.yaml
    inputs: {source: down1}
    output: down2
    enabled_if: bloom
  - type: post
    name: bloom down 3
    effect: data/effects/bloom_down.effect.yaml
    inputs: {source: down2}
    output: down3
    enabled_if: bloom
  - type: post
    name: bloom down 4
    effect: data/effects/bloom_down.effect.yaml
    inputs: {source: down3}
    output: down4
    enabled_if: bloom
  - type: post
    name: bloom down 5
    effect: data/effects/bloom_down.effect.yaml
    inputs: {source: down4}
    output: down5
    enabled_if: bloom
  - type: post
    name: bloom up 4
    effect: data/effects/bloom_up.effect.yaml
    inputs: {base: down4, smaller: down5}
    output: up4
    enabled_if: bloom
  - type: post
    name: bloom up 3
    effect: data/effects/bloom_up.effect.yaml
    inputs: {base: down3, smaller: up4}
    output: up3
    enabled_if: bloom
  - type: post
    name: bloom up 2
    effect: data/effects/bloom_up.effect.yaml
    inputs: {base: down2, smaller: up3}
    output: up2
    enabled_if: bloom
  - type: post
    name: bloom up 1
    effect: data/effects/bloom_up.effect.yaml
    inputs: {base: down1, smaller: up2}
    output: up1
    enabled_if: bloom
  - type: post
    name: bloom composite
    effect: data/effects/bloom_composite.effect.yaml
    inputs: {sceneColor: hdr, bloom: up1}
    output: bloomed
    parameters: {intensity: 0.6}
    enabled_if: bloom
    bypass: sceneColor
  # Depth of field: the gather at half resolution, then composited over the sharp image at full resolution
  # (data/effects/dof_gather.effect.yaml is the one-pass full-resolution form, tests/data/pipelines/dof_probe the reference).
  - type: post
    name: depth of field
    effect: data/effects/dof_half.effect.yaml
    inputs: {sceneColor: bloomed, sceneDepth: hdr.depth}
    output: dof_half
    enabled_if: dof
  - type: post
    name: depth of field composite
    effect: data/effects/dof_composite.effect.yaml
    inputs: {sceneColor: bloomed, sceneDepth: hdr.depth, blurred: dof_half}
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
  - type: post
    name: temporal anti-aliasing
    effect: data/effects/taa.effect.yaml
    inputs: {sceneColor: ldr, sceneDepth: hdr.depth, history: taa_history, motion: motion, motionDepth: motion.depth}
    output: taa
    parameters: {encoded: 1.0}
    enabled_if: taa
    bypass: sceneColor
  - type: post
    name: sharpen
    effect: data/effects/taa_sharpen.effect.yaml
    inputs: {sceneColor: taa}
    output: resolved
    parameters: {encode: 1.0, sharpness: 0.1}
    enabled_if: taa
    bypass: sceneColor
  # The resolve becomes the next frame's history: the two targets trade their images (no copy).
  - {type: copy, name: keep history, from: taa, target: taa_history, swap: true, enabled_if: taa}
  - type: post
    name: fxaa
    effect: data/effects/fxaa.effect.yaml
    inputs: {sceneColor: resolved}
    output: aa
    enabled_if: fxaa
    bypass: sceneColor
  - {type: ui, name: ui}
output: aa
