schema: scene/1
description: A sky following a low sun and nothing else (tests/gl/environment_test.cpp).
pipeline: data/pipelines/forward.pipeline.yaml
environment: {sky: {turbidity: 3.0}, size: 32}
lights:
  - {name: sun, type: directional, direction: [-0.6, -0.35, 0.72], color: [1, 1, 1], power: 2.0}
