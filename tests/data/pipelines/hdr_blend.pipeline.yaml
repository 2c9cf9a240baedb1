schema: pipeline/1
description: Tests - opaque then transparent queues into a 32-bit float target with a known clear colour, no post processing.
targets:
  hdr: {format: rgba32f, depth: true}
passes:
  - {type: shadows}
  - {type: scene, queue: opaque, target: hdr, clear: [0.2, 0.4, 0.6, 1.0]}
  - {type: scene, queue: transparent, target: hdr}
output: hdr
