schema: scene/1
description: >
  The seed scene: a temple (plinth, steps, columns, roof) on a tessellated heightmap island, spheres of
  brick, steel (the PBR material) and wood, a pastry model loaded from a file, and five lights - a sun,
  a point light, and red, green and blue spotlights that overlap on the white sphere - under a sky that
  follows the sun and lights everything with its diffuse light (and the steel with its reflections).
pipeline: data/pipelines/forward.pipeline.yaml
camera: {position: [11.0, 11.5, 15.0], target: [0.0, 5.6, 0.0], fov: 50, near: 0.1, far: 400}
ambient: [0.0, 0.0, 0.0]
environment: {sky: {turbidity: 2.2, ground: [0.03, 0.12, 0.3]}, intensity: 0.3, fog: {density: 0.0003, height: 0.0, falloff: 120.0}}
lights:
  - name: sun
    type: directional
    direction: [-0.45, -0.75, -0.5]
    color: [1.0, 0.94, 0.84]
    power: 2.2
    shadow: {size: 2048, depth_bias: 0.01, slope_bias: 1.5, pcf_radius: 1}
  - name: lamp
    type: point
    position: [0.0, 7.6, -2.4]
    color: [1.0, 0.72, 0.42]
    power: 5.0
    attenuation: [1.0, 0.25, 0.12]
    range: 11.0
    shadow: {size: 512, depth_bias: 0.01, pcf_radius: 1}
  - name: red spot
    type: spot
    position: [-2.2, 8.2, 3.2]
    direction: [2.2, -3.0, -1.3]
    color: [1.0, 0.05, 0.05]
    power: 14.0
    attenuation: [1.0, 0.0, 0.04]
    range: 14.0
    inner_angle: 22
    outer_angle: 34
    shadow: {size: 1024, depth_bias: 0.01}
  - name: green spot
    type: spot
    position: [0.0, 8.2, 3.6]
    direction: [0.0, -3.0, -1.7]
    color: [0.05, 1.0, 0.05]
    power: 14.0
    attenuation: [1.0, 0.0, 0.04]
    range: 14.0
    inner_angle: 22
    outer_angle: 34
    shadow: {size: 1024, depth_bias: 0.01}
  - name: blue spot
    type: spot
    position: [2.2, 8.2, 3.2]
    direction: [-2.2, -3.0, -1.3]
    color: [0.05, 0.1, 1.0]
    power: 14.0
    attenuation: [1.0, 0.0, 0.04]
    range: 14.0
    inner_angle: 22
    outer_angle: 34
    shadow: {size: 1024, depth_bias: 0.01}
objects:
  - name: island
    mesh: {type: patch_grid, size: [96.0, 96.0], cells: [16, 16]}
    material: data/materials/island.material.yaml
  - {name: plinth, mesh: {type: box, size: [14.0, 5.0, 12.0]}, material: data/materials/stone.material.yaml, transform: {position: [0.0, 1.1, 0.0]}}
  - {name: step 1, mesh: {type: box, size: [13.0, 0.3, 11.0]}, material: data/materials/stone.material.yaml, transform: {position: [0.0, 3.75, 0.0]}}
  - {name: step 2, mesh: {type: box, size: [12.0, 0.3, 10.0]}, material: data/materials/stone.material.yaml, transform: {position: [0.0, 4.05, 0.0]}}
  - {name: step 3, mesh: {type: box, size: [11.0, 0.3, 9.0]}, material: data/materials/stone.material.yaml, transform: {position: [0.0, 4.35, 0.0]}}
  - {name: column 1, mesh: {type: cylinder, radius: 0.35, height: 4.0, segments: 24}, material: data/materials/stone.material.yaml, transform: {position: [-4.5, 6.5, -3.5]}}
  - {name: column 2, mesh: {type: cylinder, radius: 0.35, height: 4.0, segments: 24}, material: data/materials/stone.material.yaml, transform: {position: [-4.5, 6.5, 3.5]}}
  - {name: column 3, mesh: {type: cylinder, radius: 0.35, height: 4.0, segments: 24}, material: data/materials/stone.material.yaml, transform: {position: [-1.5, 6.5, -3.5]}}
  - {name: column 4, mesh: {type: cylinder, radius: 0.35, height: 4.0, segments: 24}, material: data/materials/stone.material.yaml, transform: {position: [-1.5, 6.5, 3.5]}}
  - {name: column 5, mesh: {type: cylinder, radius: 0.35, height: 4.0, segments: 24}, material: data/materials/stone.material.yaml, transform: {position: [1.5, 6.5, -3.5]}}
  - {name: column 6, mesh: {type: cylinder, radius: 0.35, height: 4.0, segments: 24}, material: data/materials/stone.material.yaml, transform: {position: [1.5, 6.5, 3.5]}}
  - {name: column 7, mesh: {type: cylinder, radius: 0.35, height: 4.0, segments: 24}, material: data/materials/stone.material.yaml, transform: {position: [4.5, 6.5, -3.5]}}
  - {name: column 8, mesh: {type: cylinder, radius: 0.35, height: 4.0, segments: 24}, material: data/materials/stone.material.yaml, transform: {position: [4.5, 6.5, 3.5]}}
  - {name: column 9, mesh: {type: cylinder, radius: 0.35, height: 4.0, segments: 24}, material: data/materials/stone.material.yaml, transform: {position: [-4.5, 6.5, 0.0]}}
  - {name: column 10, mesh: {type: cylinder, radius: 0.35, height: 4.0, segments: 24}, material: data/materials/stone.material.yaml, transform: {position: [4.5, 6.5, 0.0]}}
  - {name: roof, mesh: {type: box, size: [11.4, 0.6, 9.4]}, material: data/materials/stone.material.yaml, transform: {position: [0.0, 8.8, 0.0]}}
  - {name: roof top, mesh: {type: box, size: [10.0, 0.5, 8.0]}, material: data/materials/stone.material.yaml, transform: {position: [0.0, 9.35, 0.0]}}
  - {name: brick sphere, mesh: {type: sphere, radius: 0.8, segments: 48, rings: 24}, material: data/materials/brick.material.yaml, transform: {position: [-2.4, 5.3, -1.2]}}
  - {name: metal sphere, mesh: {type: sphere, radius: 0.8, segments: 48, rings: 24}, material: data/materials/pbr/brushed_steel.material.yaml, transform: {position: [0.0, 5.3, -1.2], rotation: [0, 0, 25]}}
  - {name: wood sphere, mesh: {type: sphere, radius: 0.8, segments: 48, rings: 24}, material: data/materials/wood.material.yaml, transform: {position: [2.4, 5.3, -1.2]}}
  - {name: rgb sphere, mesh: {type: sphere, radius: 0.7, segments: 48, rings: 24}, material: data/materials/white_plastic.material.yaml, transform: {position: [0.0, 5.2, 1.9]}}
  - {name: pastry, mesh: {type: model, file: data/models/pastry.obj}, material: data/materials/pastry.material.yaml, transform: {position: [-2.6, 4.5, 2.2], rotation: [0, 30, 0], scale: 1.3}}
  - name: ocean
    mesh: {type: patch_grid, size: [16000.0, 16000.0], cells: [64, 64], growth: 1.2}
    material: data/materials/ocean.material.yaml
    queue: transparent
    cast_shadows: false
