schema: effect/1
description: >
  Tests - writes each pixel's world position (xyz) and 1 (alpha) into a float target, so a test can compare where
  the renderer put a surface with an exact answer (the skinning tests, tests/gl/skinning_test.cpp). Uses the engine's
  vertex input, so a skinned mesh is posed by its joints here as in every effect.
stages:
  vertex: shaders/surface/pbr.vert
  fragment: tests/data/shaders/world_position.frag
state:
  cull: none
  depth_test: less
