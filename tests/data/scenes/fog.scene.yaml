schema: scene/1
description: >
  Tests - height fog over a floor seen at grazing angles out to 200 m, from 3 m above it, with a box 2 m in front
  of the camera: the fog is densest at the floor (0.05 per metre at y = 0, falling by e every 4 m) and lit by a
  uniform environment. tests/gl/environment_test.cpp integrates the fog along each pixel's ray on the CPU.
pipeline: tests/data/pipelines/fog_probe.pipeline.yaml
camera: {position: [0.0, 3.0, 0.0], target: [0.0, 2.4, -10.0], fov: 50, near: 0.5, far: 500}
ambient: [0.0, 0.0, 0.0]
environment: {color: [0.6, 0.7, 0.9], intensity: 1.0, fog: {density: 0.05, height: 0.0, falloff: 4.0, color: [1.0, 0.9, 0.8]}}
objects:
  - {name: floor, mesh: {type: box, size: [400.0, 0.2, 400.0]}, material: tests/data/materials/pbr_white.material.yaml, transform: {position: [0.0, -0.1, 0.0]}}
  - {name: box, mesh: {type: box, size: [0.6, 0.6, 0.6]}, material: tests/data/materials/pbr_white.material.yaml, transform: {position: [0.8, 2.2, -2.0]}}
