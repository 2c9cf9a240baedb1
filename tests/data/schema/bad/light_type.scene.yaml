# a light without its type: at the light
schema: scene/1
pipeline: tests/data/pipelines/flat.pipeline.yaml
lights:
  - {name: sun, direction: [0, -1, 0]}
