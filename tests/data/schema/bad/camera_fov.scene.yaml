# a field of view beyond 170 degrees: at the value
schema: scene/1
pipeline: tests/data/pipelines/flat.pipeline.yaml
camera: {position: [0, 0, 5], fov: 200}
