schema: scene/1
description: Crack test - the island terrain alone over magenta, lit by a sun without shadows.
pipeline: tests/data/pipelines/flat.pipeline.yaml
camera: {position: [30.0, 25.0, 40.0], target: [0.0, 0.0, 0.0], fov: 60}
ambient: [0.3, 0.3, 0.3]
lights:
  - {name: sun, type: directional, direction: [-0.4, -1, -0.3], color: [1, 1, 1], power: 1}
objects:
  - name: island
    mesh: {type: patch_grid, size: [96.0, 96.0], cells: [16, 16]}
    material: data/materials/island.material.yaml
