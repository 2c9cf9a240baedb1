# a target of zero size: at the value
schema: pipeline/1
targets:
  color: {format: rgba8, scale: 0}
passes:
  - {type: scene, queue: opaque, target: color}
output: color
