schema: scene/1
description: Tests - no objects; the pipeline draws a synthetic input and runs the fast bloom on it.
pipeline: tests/data/pipelines/bloom_fast.pipeline.yaml
