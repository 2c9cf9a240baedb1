schema: scene/1
description: >
  Exact-answer shadows, directional light: a low sun (about 20 degrees above the horizon) over a floor with a
  plate 5 cm above it, a post, a wall and a tilted slab; a CPU ray cast gives every pixel.
pipeline: tests/data/pipelines/hdr.pipeline.yaml
camera: {position: [1.0, 6.5, 5.0], target: [0.0, 0.0, 0.0], fov: 55}
ambient: [0.1, 0.1, 0.1]
lights:
  - {name: sun, type: directional, direction: [-0.9, -0.36, -0.25], color: [1, 1, 1], power: 1.0, shadow: {size: 2048, pcf_radius: 1}}
objects:
  - {name: floor, mesh: {type: box, size: [12, 0.2, 12]}, material: tests/data/materials/matte.material.yaml, transform: {position: [0, -0.1, 0]}}
  - {name: plate, mesh: {type: box, size: [0.8, 0.02, 0.8]}, material: tests/data/materials/matte.material.yaml, transform: {position: [1.0, 0.06, 0.5]}}
  - {name: post, mesh: {type: box, size: [0.3, 1.5, 0.3]}, material: tests/data/materials/matte.material.yaml, transform: {position: [-0.5, 0.75, -1.2]}}
  - {name: wall, mesh: {type: box, size: [0.2, 1.0, 2.0]}, material: tests/data/materials/matte.material.yaml, transform: {position: [1.8, 0.5, -1.0]}}
  - {name: slab, mesh: {type: box, size: [1.2, 0.1, 0.8]}, material: tests/data/materials/matte.material.yaml, transform: {position: [-1.6, 0.6, 1.0], rotation: [0, 20, 25]}}
