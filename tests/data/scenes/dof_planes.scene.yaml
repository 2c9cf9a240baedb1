schema: scene/1
description: Tests - a checkered plane at the focus distance (left) in front of another far behind it (right).
pipeline: data/pipelines/forward.pipeline.yaml
camera: {position: [0.0, 0.0, 0.0], target: [0.0, 0.0, -1.0], fov: 50, near: 0.1, far: 200, focus_distance: 18.0, focus_range: 8.0}
ambient: [0.8, 0.8, 0.8]
lights:
  - {name: key, type: directional, direction: [0.0, 0.0, -1.0], color: [1, 1, 1], power: 0.2}
objects:
  - {name: focus plane, mesh: {type: box, size: [8.0, 6.0, 0.1], uv_scale: [0.4, 0.4]}, material: tests/data/materials/checker.material.yaml, transform: {position: [-4.5, 0.0, -18.0]}}
  - {name: far plane, mesh: {type: box, size: [80.0, 60.0, 0.1], uv_scale: [0.13, 0.13]}, material: tests/data/materials/checker.material.yaml, transform: {position: [0.0, 0.0, -60.0]}}
