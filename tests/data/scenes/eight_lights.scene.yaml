schema: scene/1
description: Eight lights of every kind, all casting shadows (2D, cube with each method), over the first scene's objects.
pipeline: data/pipelines/forward.pipeline.yaml
camera: {position: [0.0, 6.0, 10.0], target: [0.0, 0.5, 0.0]}
lights:
  - {name: sun, type: directional, direction: [-0.4, -1, -0.3], color: [1, 1, 1], power: 1, shadow: {size: 256}}
  - {name: moon, type: directional, direction: [0.5, -1, 0.2], color: [0.3, 0.3, 0.5], power: 0.5, shadow: {size: 256}}
  - {name: point geometry, type: point, position: [2, 2, 2], color: [1, 0.5, 0.2], power: 3, range: 10, shadow: {size: 64, method: geometry}}
  - {name: point instanced, type: point, position: [-2, 2, 2], color: [0.2, 0.5, 1], power: 3, range: 10, shadow: {size: 64, method: instanced}}
  - {name: point six, type: point, position: [0, 2, -2], color: [0.5, 1, 0.2], power: 3, range: 10, shadow: {size: 64, method: six_pass}}
  - {name: narrow spot, type: spot, position: [0, 5, 0], direction: [0, -1, 0], color: [1, 1, 1], power: 4, range: 10, inner_angle: 20, outer_angle: 40, shadow: {size: 128}}
  - {name: wide spot, type: spot, position: [3, 3, 0], direction: [-1, -1, 0], color: [1, 0.2, 1], power: 4, range: 10, inner_angle: 90, outer_angle: 140, shadow: {size: 64}}
  - {name: plain point, type: point, position: [0, 1, 3], color: [1, 1, 1], power: 1, range: 5}
objects:
  - name: ground
    mesh: {type: patch_grid, size: [16.0, 16.0], cells: [4, 4]}
    material: data/materials/first_ground.material.yaml
  - {name: ball, mesh: {type: sphere, radius: 1.0}, material: data/materials/red_plastic.material.yaml, transform: {position: [0, 2, 0]}}
  - {name: box, mesh: {type: box, size: [1, 1, 1]}, material: data/materials/brick.material.yaml, transform: {position: [2, 0.5, -1]}}
  - {name: column, mesh: {type: cylinder, radius: 0.3, height: 2}, material: data/materials/stone.material.yaml, transform: {position: [-2, 1, -1]}}
