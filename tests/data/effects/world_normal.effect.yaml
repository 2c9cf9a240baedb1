schema: effect/1
description: >
  Tests - writes each pixel's world-space normal (xyz, normalised) and 1 (alpha) into a float target, so a test can
  compare the renderer's shading normals with an exact answer (the skinning tests, tests/gl/skinning_test.cpp).
stages:
  vertex: shaders/surface/pbr.vert
  fragment: tests/data/shaders/world_normal.frag
state:
  cull: none
  depth_test: less
