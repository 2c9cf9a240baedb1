schema: pipeline/1
description: Tests - the scene into a 32-bit float target, no post processing, so pixels can be compared with CPU references.
targets:
  hdr: {format: rgba32f, depth: true}
passes:
  - {type: shadows}
  - {type: scene, queue: opaque, target: hdr, clear: [0, 0, 0, 0]}
output: hdr
