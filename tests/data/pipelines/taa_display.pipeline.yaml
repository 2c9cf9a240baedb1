schema: pipeline/1
description: >
  Tests - temporal anti-aliasing as a player sees it: the opaque scene in half floats, ACES tone mapping without
  dither, then the resolve of the tone-mapped image, its history and sharpening into the 8-bit output
  (tests/gl/temporal_aa_test.cpp; the switch off gives the same pipeline without it).
switches: {taa: true, motion_vectors: true}
jitter_if: taa
targets:
  hdr: {format: rgba16f, depth: true, samples: 1}
  ldr: {format: rgba8}
  taa: {format: rgba16f}
  # Objects that moved since the last frame: their screen motion, and their depth (the motion pass).
  motion: {format: rgba16f, depth: true}
  taa_history: {format: rgba16f}
  resolved: {format: rgba8}
passes:
  - {type: shadows}
  - {type: scene, queue: opaque, target: hdr, clear: [0.46, 0.62, 0.80, 1.0]}
  - {type: scene, name: motion, queue: opaque, target: motion, clear: [0, 0, 0, 0], motion: true, enabled_if: motion_vectors}
  - type: post
    name: tonemap
    effect: data/effects/tonemap.effect.yaml
    inputs: {sceneColor: hdr}
    output: ldr
    parameters: {ev100: -0.263034406, dither: 0.0}
    axes: {TONEMAP: aces}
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
    parameters: {encode: 1.0, sharpness: 0.0}
    enabled_if: taa
    bypass: sceneColor
  # The resolve becomes the next frame's history: the two targets trade their images (no copy).
  - {type: copy, name: keep history, from: taa, target: taa_history, swap: true, enabled_if: taa}
output: resolved
