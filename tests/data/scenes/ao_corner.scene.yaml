schema: scene/1
description: >
  Tests - a floor (y = 0) meeting a wall (x = 0) at a right angle, seen from 2.5 m up, the far floor at grazing
  angles: the ambient occlusion of every floor and wall pixel against a CPU integral over its hemisphere.
pipeline: tests/data/pipelines/ao_probe.pipeline.yaml
camera: {position: [4.0, 2.5, 5.0], target: [0.3, 0.4, 0.0], fov: 60, near: 0.1, far: 100}
ambient: [1.0, 1.0, 1.0]
objects:
  - {name: floor, mesh: {type: box, size: [40.0, 0.2, 40.0]}, material: tests/data/materials/matte.material.yaml, transform: {position: [0.0, -0.1, 0.0]}}
  - {name: wall, mesh: {type: box, size: [0.2, 8.0, 40.0]}, material: tests/data/materials/matte.material.yaml, transform: {position: [-0.1, 4.0, 0.0]}}
