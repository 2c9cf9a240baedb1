schema: scene/1
description: Terrain on a linear height ramp (the test writes the ramp texture and points the material at it).
pipeline: tests/data/pipelines/hdr.pipeline.yaml
camera: {position: [0.0, 30.0, 0.01], target: [0.0, 0.0, 0.0], fov: 60}
lights:
  - {name: sun, type: directional, direction: [0, -1, 0], color: [1, 1, 1], power: 1}
objects:
  - name: ramp
    mesh: {type: patch_grid, size: [32.0, 32.0], cells: [4, 4]}
    material: data/materials/first_ground.material.yaml
