schema: scene/1
description: Ocean seen from above into a float target; the test switches the effect's debug views.
pipeline: tests/data/pipelines/hdr.pipeline.yaml
camera: {position: [0.0, 30.0, 0.01], target: [0.0, 0.0, 0.0], fov: 60}
lights:
  - {name: sun, type: directional, direction: [-0.3, -1, -0.2], color: [1, 1, 1], power: 1}
objects:
  - name: ocean
    mesh: {type: patch_grid, size: [40.0, 40.0], cells: [8, 8]}
    material: data/materials/ocean.material.yaml
