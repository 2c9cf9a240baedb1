schema: scene/1
description: A point light at the origin with one box on each of the six axes (cube shadow tests).
pipeline: data/pipelines/forward.pipeline.yaml
camera: {position: [6.0, 5.0, 9.0], target: [0.0, 0.0, 0.0]}
lights:
  - {name: bulb, type: point, position: [0, 0, 0], color: [1, 1, 1], power: 4, range: 10, shadow: {size: 64, depth_bias: 0.01, method: geometry}}
objects:
  - {name: px, mesh: {type: box, size: [1, 1, 1]}, material: data/materials/red_plastic.material.yaml, transform: {position: [3, 0, 0]}}
  - {name: nx, mesh: {type: box, size: [1, 1, 1]}, material: data/materials/red_plastic.material.yaml, transform: {position: [-3, 0, 0]}}
  - {name: py, mesh: {type: box, size: [1, 1, 1]}, material: data/materials/red_plastic.material.yaml, transform: {position: [0, 3, 0]}}
  - {name: ny, mesh: {type: box, size: [1, 1, 1]}, material: data/materials/red_plastic.material.yaml, transform: {position: [0, -3, 0]}}
  - {name: pz, mesh: {type: box, size: [1, 1, 1]}, material: data/materials/red_plastic.material.yaml, transform: {position: [0, 0, 3]}}
  - {name: nz, mesh: {type: box, size: [1, 1, 1]}, material: data/materials/red_plastic.material.yaml, transform: {position: [0, 0, -3]}}
