schema: scene/1
description: Golden - the island's shore and the ocean from a low angle at a fixed time (thickness blending, foam, specular).
pipeline: data/pipelines/forward.pipeline.yaml
camera: {position: [38.0, 6.0, 38.0], target: [10.0, 0.0, 10.0], fov: 60}
ambient: [0.12, 0.13, 0.16]
lights:
  - {name: sun, type: directional, direction: [-0.6, -0.5, -0.4], color: [1.0, 0.92, 0.8], power: 2.5, shadow: {size: 512}}
objects:
  - name: island
    mesh: {type: patch_grid, size: [96.0, 96.0], cells: [16, 16]}
    material: data/materials/island.material.yaml
  - name: ocean
    mesh: {type: patch_grid, size: [200.0, 200.0], cells: [20, 20]}
    material: data/materials/ocean.material.yaml
    queue: transparent
    cast_shadows: false
