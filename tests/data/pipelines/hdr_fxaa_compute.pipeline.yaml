schema: pipeline/1
description: Tests - hdr_fxaa.pipeline.yaml with the FXAA pass in its compute form.
post_form: compute
targets:
  hdr: {format: rgba32f, depth: true}
  aa: {format: rgba32f}
passes:
  - {type: shadows}
  - {type: scene, queue: opaque, target: hdr, clear: [0, 0, 0, 0]}
  - {type: post, name: fxaa, effect: data/effects/fxaa.effect.yaml, inputs: {sceneColor: hdr}, output: aa}
output: aa
