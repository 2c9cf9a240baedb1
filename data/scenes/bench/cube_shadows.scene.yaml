schema: scene/1
description: Benchmark - two point lights with cube shadows over a grid of spheres, boxes and a tessellated displaced terrain.
pipeline: data/pipelines/forward.pipeline.yaml
camera: {position: [0.0, 12.0, 16.0], target: [0.0, 0.0, 0.0]}
ambient: [0.05, 0.05, 0.05]
lights:
  - {name: left bulb, type: point, position: [-3, 3, 0], color: [1, 0.8, 0.6], power: 8, range: 14, attenuation: [1, 0.1, 0.05], shadow: {size: 512, depth_bias: 0.01}}
  - {name: right bulb, type: point, position: [3, 3, 0], color: [0.6, 0.8, 1], power: 8, range: 14, attenuation: [1, 0.1, 0.05], shadow: {size: 512, depth_bias: 0.01}}
objects:
  - name: ground
    mesh: {type: patch_grid, size: [24.0, 24.0], cells: [8, 8]}
    material: data/materials/first_ground.material.yaml
  - {name: caster 0, mesh: {type: sphere, radius: 0.6, segments: 32, rings: 16}, material: data/materials/red_plastic.material.yaml, transform: {position: [-4, 1.8, -4]}}
  - {name: caster 1, mesh: {type: box, size: [1, 1.6, 1]}, material: data/materials/red_plastic.material.yaml, transform: {position: [-4, 1.8, -2]}}
  - {name: caster 2, mesh: {type: sphere, radius: 0.6, segments: 32, rings: 16}, material: data/materials/red_plastic.material.yaml, transform: {position: [-4, 1.8, 0]}}
  - {name: caster 3, mesh: {type: box, size: [1, 1.6, 1]}, material: data/materials/red_plastic.material.yaml, transform: {position: [-4, 1.8, 2]}}
  - {name: caster 4, mesh: {type: sphere, radius: 0.6, segments: 32, rings: 16}, material: data/materials/red_plastic.material.yaml, transform: {position: [-4, 1.8, 4]}}
  - {name: caster 5, mesh: {type: box, size: [1, 1.6, 1]}, material: data/materials/red_plastic.material.yaml, transform: {position: [-2, 1.8, -4]}}
  - {name: caster 6, mesh: {type: sphere, radius: 0.6, segments: 32, rings: 16}, material: data/materials/red_plastic.material.yaml, transform: {position: [-2, 1.8, -2]}}
  - {name: caster 7, mesh: {type: box, size: [1, 1.6, 1]}, material: data/materials/red_plastic.material.yaml, transform: {position: [-2, 1.8, 0]}}
  - {name: caster 8, mesh: {type: sphere, radius: 0.6, segments: 32, rings: 16}, material: data/materials/red_plastic.material.yaml, transform: {position: [-2, 1.8, 2]}}
  - {name: caster 9, mesh: {type: box, size: [1, 1.6, 1]}, material: data/materials/red_plastic.material.yaml, transform: {position: [-2, 1.8, 4]}}
  - {name: caster 10, mesh: {type: sphere, radius: 0.6, segments: 32, rings: 16}, material: data/materials/red_plastic.material.yaml, transform: {position: [0, 1.8, -4]}}
  - {name: caster 11, mesh: {type: box, size: [1, 1.6, 1]}, material: data/materials/red_plastic.material.yaml, transform: {position: [0, 1.8, -2]}}
  - {name: caster 12, mesh: {type: sphere, radius: 0.6, segments: 32, rings: 16}, material: data/materials/red_plastic.material.yaml, transform: {position: [0, 1.8, 0]}}
  - {name: caster 13, mesh: {type: box, size: [1, 1.6, 1]}, material: data/materials/red_plastic.material.yaml, transform: {position: [0, 1.8, 2]}}
  - {name: caster 14, mesh: {type: sphere, radius: 0.6, segments: 32, rings: 16}, material: data/materials/red_plastic.material.yaml, transform: {position: [0, 1.8, 4]}}
  - {name: caster 15, mesh: {type: box, size: [1, 1.6, 1]}, material: data/materials/red_plastic.material.yaml, transform: {position: [2, 1.8, -4]}}
  - {name: caster 16, mesh: {type: sphere, radius: 0.6, segments: 32, rings: 16}, material: data/materials/red_plastic.material.yaml, transform: {position: [2, 1.8, -2]}}
  - {name: caster 17, mesh: {type: box, size: [1, 1.6, 1]}, material: data/materials/red_plastic.material.yaml, transform: {position: [2, 1.8, 0]}}
  - {name: caster 18, mesh: {type: sphere, radius: 0.6, segments: 32, rings: 16}, material: data/materials/red_plastic.material.yaml, transform: {position: [2, 1.8, 2]}}
  - {name: caster 19, mesh: {type: box, size: [1, 1.6, 1]}, material: data/materials/red_plastic.material.yaml, transform: {position: [2, 1.8, 4]}}
  - {name: caster 20, mesh: {type: sphere, radius: 0.6, segments: 32, rings: 16}, material: data/materials/red_plastic.material.yaml, transform: {position: [4, 1.8, -4]}}
  - {name: caster 21, mesh: {type: box, size: [1, 1.6, 1]}, material: data/materials/red_plastic.material.yaml, transform: {position: [4, 1.8, -2]}}
  - {name: caster 22, mesh: {type: sphere, radius: 0.6, segments: 32, rings: 16}, material: data/materials/red_plastic.material.yaml, transform: {position: [4, 1.8, 0]}}
  - {name: caster 23, mesh: {type: box, size: [1, 1.6, 1]}, material: data/materials/red_plastic.material.yaml, transform: {position: [4, 1.8, 2]}}
  - {name: caster 24, mesh: {type: sphere, radius: 0.6, segments: 32, rings: 16}, material: data/materials/red_plastic.material.yaml, transform: {position: [4, 1.8, 4]}}
