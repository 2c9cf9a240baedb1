# a misspelt object key: at the key, and the missing material at the object
schema: scene/1
pipeline: tests/data/pipelines/flat.pipeline.yaml
objects:
  - {name: ball, mesh: sphere, materal: data/materials/red_plastic.material.yaml}
