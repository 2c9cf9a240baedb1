schema: pipeline/1
description: Tests - the scene into a float target, then the gather depth of field alone into another, so a blurred edge can be measured in linear values.
targets:
  hdr: {format: rgba32f, depth: true}
  dof: {format: rgba32f}
passes:
  - {type: scene, queue: opaque, target: hdr, clear: [0, 0, 0, 1]}
  - {type: post, name: depth of field, effect: data/effects/dof_gather.effect.yaml, inputs: {sceneColor: hdr, sceneDepth: hdr.depth}, output: dof, parameters: {maxRadius: 16.0}}
output: dof
