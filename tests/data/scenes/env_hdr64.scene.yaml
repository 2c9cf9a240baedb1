schema: scene/1
description: The generated HDR environment as a 64-texel cube and nothing else (tests/gl/environment_test.cpp).
pipeline: data/pipelines/forward.pipeline.yaml
environment: {image: data/environments/studio_sky.hdr, size: 64}
