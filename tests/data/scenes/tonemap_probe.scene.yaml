schema: scene/1
description: Nothing but a uniform environment, whose radiance the tone mapping tests set per frame (tests/gl/tonemap_test.cpp).
pipeline: tests/data/pipelines/tonemap_aces.pipeline.yaml
environment: {color: [1.0, 1.0, 1.0], size: 16}
