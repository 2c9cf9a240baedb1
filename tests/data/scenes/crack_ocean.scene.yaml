schema: scene/1
description: >
  Crack test - the ocean alone over magenta, waves moving, on a grid whose cells grow outwards (each ring of
  cells 1.15 times the one inside it), tessellated by distance and by screen size, with the displacement fading
  by distance: a shared edge must stay shared.
pipeline: tests/data/pipelines/flat.pipeline.yaml
camera: {position: [30.0, 25.0, 40.0], target: [0.0, 0.0, 0.0], fov: 60, far: 3000}
ambient: [0.3, 0.3, 0.3]
lights:
  - {name: sun, type: directional, direction: [-0.4, -1, -0.3], color: [1, 1, 1], power: 1}
objects:
  - name: sea
    mesh: {type: patch_grid, size: [2000.0, 2000.0], cells: [40, 40], growth: 1.15}
    material: tests/data/materials/opaque_water.material.yaml
