schema: pipeline/1
description: Tests - the scene into a float target, then the half-resolution gather and its full-resolution composite, so a blurred edge can be measured in linear values.
targets:
  hdr: {format: rgba32f, depth: true}
  dof_half: {format: rgba16f, scale: 0.5}
  dof: {format: rgba32f}
passes:
  - {type: scene, queue: opaque, target: hdr, clear: [0, 0, 0, 1]}
  - {type: post, name: depth of field, effect: data/effects/dof_half.effect.yaml, inputs: {sceneColor: hdr, sceneDepth: hdr.depth}, output: dof_half, parameters: {maxRadius: 16.0}}
  - {type: post, name: depth of field composite, effect: data/effects/dof_composite.effect.yaml, inputs: {sceneColor: hdr, sceneDepth: hdr.depth, blurred: dof_half}, output: dof, parameters: {maxRadius: 16.0}}
output: dof
