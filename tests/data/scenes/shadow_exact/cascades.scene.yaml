schema: scene/1
description: >
  Exact-answer shadows, cascades: a 10 cm cube hovering 10 cm above the floor 2 m from the camera, and a block
  60 m away shadowing a far wall, under one sun with three cascades over 100 m. A single map fitted to this
  300 m floor has 15 cm texels and cannot show the cube's shadow; the first cascade's are 5 mm.
pipeline: tests/data/pipelines/hdr.pipeline.yaml
camera: {position: [0.0, 1.2, 4.0], target: [0.0, 0.0, -2.0], fov: 50, near: 0.1, far: 300}
ambient: [0.1, 0.1, 0.1]
lights:
  - {name: sun, type: directional, direction: [-0.4, -0.5, -0.77], color: [1, 1, 1], power: 1.0,
     shadow: {size: 2048, pcf_radius: 1, cascades: 3, distance: 100, split: 0.8}}
objects:
  - {name: floor, mesh: {type: box, size: [300, 0.2, 300]}, material: tests/data/materials/matte.material.yaml, transform: {position: [0, -0.1, 0]}}
  - {name: cube, mesh: {type: box, size: [0.1, 0.1, 0.1]}, material: tests/data/materials/matte.material.yaml, transform: {position: [0.2, 0.15, 2.2]}}
  - {name: far wall, mesh: {type: box, size: [40, 16, 1]}, material: tests/data/materials/matte.material.yaml, transform: {position: [0, 8, -60.5]}}
  - {name: far block, mesh: {type: box, size: [3, 3, 3]}, material: tests/data/materials/matte.material.yaml, transform: {position: [2, 7, -55]}}
