schema: scene/1
description: >
  Tests (tests/gl/deferred_test.cpp) - deferred against forward shading: PBR objects (textured with normal and
  occlusion maps, metal, a clear coat that its gbuffer variant lights in place) among objects that light
  themselves (the terrain ground, a seed-material column in front of a PBR box), under eight shadowed lights of
  every kind and the sky's environment light.
pipeline: data/pipelines/forward.pipeline.yaml
camera: {position: [0.0, 4.0, 9.0], target: [0.0, 0.8, 0.0]}
environment: {sky: {turbidity: 3.0, ground: [0.3, 0.28, 0.25]}, intensity: 0.3}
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
  - {name: gold ball, mesh: {type: sphere, radius: 1.0}, material: data/materials/pbr/gold_r40.material.yaml, transform: {position: [0, 1.2, 0]}}
  - {name: brick box, mesh: {type: box, size: [1.4, 1.4, 1.4]}, material: data/materials/pbr/brick.material.yaml, transform: {position: [2.2, 0.7, -0.5], rotation: [0, 30, 0]}}
  - {name: seed column, mesh: {type: cylinder, radius: 0.3, height: 2}, material: data/materials/stone.material.yaml, transform: {position: [1.7, 1.0, 0.8]}}
  - {name: coated ball, mesh: {type: sphere, radius: 0.6}, material: tests/data/materials/pbr_clearcoat.material.yaml, transform: {position: [-2.2, 0.6, 0.5]}}
  - {name: rough dielectric, mesh: {type: box, size: [1.0, 2.0, 1.0]}, material: data/materials/pbr/dielectric_r80.material.yaml, transform: {position: [-1.0, 1.0, -2.0]}}
