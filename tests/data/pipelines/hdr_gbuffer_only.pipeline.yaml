schema: pipeline/1
description: Tests - a G-buffer drawn and never lit (no lighting pass), the control that shows the gbuffer variants leave the lighting to that pass.
targets:
  hdr: {format: rgba32f, depth: true}
  gbuffer0: {format: rgba16f}
  gbuffer1: {format: rgba16f}
  gbuffer2: {format: rgba16f}
passes:
  - {type: shadows}
  - {type: scene, queue: opaque, target: hdr, clear: [0, 0, 0, 0], gbuffer: [gbuffer0, gbuffer1, gbuffer2]}
output: hdr
