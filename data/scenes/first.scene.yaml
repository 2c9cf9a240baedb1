schema: scene/1
description: The foundation's first scene - a tessellated, displaced plane and a lit sphere.
pipeline: data/pipelines/forward.pipeline.yaml
camera: {position: [0.0, 5.0, 11.0], target: [0.0, 0.5, 0.0], fov: 55}
ambient: [0.08, 0.09, 0.11]
lights:
  - name: sun
    type: directional
    direction: [-0.5, -1.0, -0.35]
    color: [1.0, 0.95, 0.85]
    power: 2.5
    shadow: {size: 1024, depth_bias: 0.01, pcf_radius: 1}
  - name: lamp
    type: point
    position: [2.5, 2.5, 2.0]
    color: [1.0, 0.7, 0.4]
    power: 6.0
    attenuation: [1.0, 0.2, 0.15]
    range: 12.0
    shadow: {size: 256, depth_bias: 0.01}
objects:
  - name: ground
    mesh: {type: patch_grid, size: [16.0, 16.0], cells: [8, 8]}
    material: data/materials/first_ground.material.yaml
    transform: {position: [0.0, 0.0, 0.0]}
  - name: ball
    mesh: {type: sphere, radius: 1.0, segments: 48, rings: 24}
    material: data/materials/red_plastic.material.yaml
    transform: {position: [0.0, 2.0, 0.0]}
