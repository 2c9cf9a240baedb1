schema: scene/1
description: Benchmark - eight shadowed lights of every kind over the first scene's terrain and five spheres (bench lights=1..8).
pipeline: data/pipelines/forward.pipeline.yaml
camera: {position: [0.0, 10.0, 16.0], target: [0.0, 1.0, 0.0]}
ambient: [0.05, 0.05, 0.06]
lights:
  - {name: light 1, type: directional, direction: [-0.4, -1, -0.3], color: [1, 0.95, 0.9], power: 1.5, shadow: {size: 1024}}
  - {name: light 2, type: point, position: [4.24, 3.0, 4.24], color: [1, 0.8, 0.6], power: 4, range: 14, attenuation: [1, 0.1, 0.05], shadow: {size: 256}}
  - {name: light 3, type: spot, position: [0.0, 5.0, 6.0], direction: [-0.0, -5.0, -6.0], color: [0.6, 0.8, 1], power: 8, range: 16, inner_angle: 30, outer_angle: 45, shadow: {size: 512}}
  - {name: light 4, type: point, position: [-4.24, 3.0, 4.24], color: [1, 0.8, 0.6], power: 4, range: 14, attenuation: [1, 0.1, 0.05], shadow: {size: 256}}
  - {name: light 5, type: spot, position: [-6.0, 5.0, 0.0], direction: [6.0, -5.0, -0.0], color: [0.6, 0.8, 1], power: 8, range: 16, inner_angle: 30, outer_angle: 45, shadow: {size: 512}}
  - {name: light 6, type: point, position: [-4.24, 3.0, -4.24], color: [1, 0.8, 0.6], power: 4, range: 14, attenuation: [1, 0.1, 0.05], shadow: {size: 256}}
  - {name: light 7, type: spot, position: [-0.0, 5.0, -6.0], direction: [0.0, -5.0, 6.0], color: [0.6, 0.8, 1], power: 8, range: 16, inner_angle: 30, outer_angle: 45, shadow: {size: 512}}
  - {name: light 8, type: point, position: [4.24, 3.0, -4.24], color: [1, 0.8, 0.6], power: 4, range: 14, attenuation: [1, 0.1, 0.05], shadow: {size: 256}}
objects:
  - name: ground
    mesh: {type: patch_grid, size: [24.0, 24.0], cells: [8, 8]}
    material: data/materials/first_ground.material.yaml
  - {name: sphere 0, mesh: {type: sphere, radius: 0.8}, material: data/materials/brick.material.yaml, transform: {position: [-3, 1.5, -3]}}
  - {name: sphere 1, mesh: {type: sphere, radius: 0.8}, material: data/materials/brick.material.yaml, transform: {position: [3, 1.5, -3]}}
  - {name: sphere 2, mesh: {type: sphere, radius: 0.8}, material: data/materials/brick.material.yaml, transform: {position: [-3, 1.5, 3]}}
  - {name: sphere 3, mesh: {type: sphere, radius: 0.8}, material: data/materials/brick.material.yaml, transform: {position: [3, 1.5, 3]}}
  - {name: sphere 4, mesh: {type: sphere, radius: 0.8}, material: data/materials/brick.material.yaml, transform: {position: [0, 1.5, 0]}}
