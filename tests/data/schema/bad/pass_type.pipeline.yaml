# an unknown pass type: at the value
schema: pipeline/1
targets:
  color: {format: rgba8, depth: true}
passes:
  - {type: scenery, queue: opaque, target: color}
output: color
