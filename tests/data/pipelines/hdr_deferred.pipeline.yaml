schema: pipeline/1
description: Tests - hdr.pipeline.yaml with deferred shading - the opaque queue's PBR materials into a G-buffer of the shipped formats, lit by the compute pass - into a 32-bit float target, no post processing.
switches: {deferred: true}
targets:
  hdr: {format: rgba32f, depth: true}
  gbuffer0: {format: rgba16f}
  gbuffer1: {format: rgba16f}
  gbuffer2: {format: rgba16f}
passes:
  - {type: shadows}
  - {type: scene, queue: opaque, target: hdr, clear: [0, 0, 0, 0], gbuffer: [gbuffer0, gbuffer1, gbuffer2], gbuffer_if: deferred}
  - type: post
    name: deferred lighting
    effect: data/effects/deferred_lighting.effect.yaml
    inputs: {sceneColor: hdr, sceneDepth: hdr.depth, gbuffer0: gbuffer0, gbuffer1: gbuffer1, gbuffer2: gbuffer2}
    output: hdr
    enabled_if: deferred
    form: compute
output: hdr
