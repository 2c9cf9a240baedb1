schema: pipeline/1
description: Tests - the opaque queue into an 8-bit target over a magenta background, nothing else.
targets:
  color: {format: rgba8, depth: true}
passes:
  - {type: scene, queue: opaque, target: color, clear: [1, 0, 1, 1]}
output: color
