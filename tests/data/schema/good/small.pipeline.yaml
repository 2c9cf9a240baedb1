schema: pipeline/1
post_form: fragment
switches: {tonemap: true}
targets:
  hdr: {format: rgba16f, scale: 1.0, depth: true}
  ldr: {format: rgba8, mips: 1}
passes:
  - {type: shadows, name: shadows}
  - {type: scene, name: opaque, queue: opaque, target: hdr, clear: [0, 0, 0, 1]}
  - {type: post, name: tonemap, effect: data/effects/tonemap.effect.yaml, inputs: {sceneColor: hdr}, output: ldr, parameters: {ev100: -0.263}, enabled_if: tonemap}
output: ldr
