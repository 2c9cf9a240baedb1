schema: pipeline/1
description: Tests - hdr.pipeline.yaml with a transparent queue after a copy of the opaque scene's colour (with mips), which transmissive materials refract; no post processing.
targets:
  hdr: {format: rgba32f, depth: true}
  scene_color: {format: rgba16f, mips: 12}
passes:
  - {type: shadows}
  - {type: scene, queue: opaque, target: hdr, clear: [0, 0, 0, 0]}
  - {type: copy, name: copy colour, from: hdr, target: scene_color}
  - {type: scene, queue: transparent, target: hdr}
output: hdr
