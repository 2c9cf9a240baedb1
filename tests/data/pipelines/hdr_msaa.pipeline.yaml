schema: pipeline/1
description: Tests - hdr.pipeline.yaml with the scene drawn at 4 samples a pixel (MSAA), resolved for the output.
targets:
  hdr: {format: rgba32f, depth: true, samples: 4}
passes:
  - {type: shadows}
  - {type: scene, queue: opaque, target: hdr, clear: [0, 0, 0, 0]}
output: hdr
