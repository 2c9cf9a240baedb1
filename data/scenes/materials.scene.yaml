schema: scene/1
description: >
  The PBR material row: roughness 0 to 1 from left to right, gold metal above, a red dielectric below, under a
  sun and the sky that follows it (the environment lights them: diffuse from its spherical harmonics,
  reflections from its prefiltered cube map).
pipeline: data/pipelines/forward.pipeline.yaml
camera: {position: [0.0, 1.5, 8.5], target: [0.0, 1.2, 0.0], fov: 45, focus_distance: 8.5}
ambient: [0.0, 0.0, 0.0]
environment: {sky: {turbidity: 3.0, ground: [0.3, 0.28, 0.25]}, intensity: 0.3}
lights:
  - name: sun
    type: directional
    direction: [-0.4, -0.6, -0.7]
    color: [1.0, 0.96, 0.9]
    power: 3.0
    shadow: {size: 1024, depth_bias: 0.01, slope_bias: 1.5, pcf_radius: 1}
objects:
  - name: floor
    mesh: {type: box, size: [12.0, 0.2, 6.0]}
    material: data/materials/stone.material.yaml
    transform: {position: [0.0, -0.1, 0.0]}
  - name: gold_0
    mesh: {type: sphere, radius: 0.6, segments: 48, rings: 24}
    material: data/materials/pbr/gold_r0.material.yaml
    transform: {position: [-3.75, 2.00, 0.0]}
  - name: gold_20
    mesh: {type: sphere, radius: 0.6, segments: 48, rings: 24}
    material: data/materials/pbr/gold_r20.material.yaml
    transform: {position: [-2.25, 2.00, 0.0]}
  - name: gold_40
    mesh: {type: sphere, radius: 0.6, segments: 48, rings: 24}
    material: data/materials/pbr/gold_r40.material.yaml
    transform: {position: [-0.75, 2.00, 0.0]}
  - name: gold_60
    mesh: {type: sphere, radius: 0.6, segments: 48, rings: 24}
    material: data/materials/pbr/gold_r60.material.yaml
    transform: {position: [0.75, 2.00, 0.0]}
  - name: gold_80
    mesh: {type: sphere, radius: 0.6, segments: 48, rings: 24}
    material: data/materials/pbr/gold_r80.material.yaml
    transform: {position: [2.25, 2.00, 0.0]}
  - name: gold_100
    mesh: {type: sphere, radius: 0.6, segments: 48, rings: 24}
    material: data/materials/pbr/gold_r100.material.yaml
    transform: {position: [3.75, 2.00, 0.0]}
  - name: dielectric_0
    mesh: {type: sphere, radius: 0.6, segments: 48, rings: 24}
    material: data/materials/pbr/dielectric_r0.material.yaml
    transform: {position: [-3.75, 0.60, 0.0]}
  - name: dielectric_20
    mesh: {type: sphere, radius: 0.6, segments: 48, rings: 24}
    material: data/materials/pbr/dielectric_r20.material.yaml
    transform: {position: [-2.25, 0.60, 0.0]}
  - name: dielectric_40
    mesh: {type: sphere, radius: 0.6, segments: 48, rings: 24}
    material: data/materials/pbr/dielectric_r40.material.yaml
    transform: {position: [-0.75, 0.60, 0.0]}
  - name: dielectric_60
    mesh: {type: sphere, radius: 0.6, segments: 48, rings: 24}
    material: data/materials/pbr/dielectric_r60.material.yaml
    transform: {position: [0.75, 0.60, 0.0]}
  - name: dielectric_80
    mesh: {type: sphere, radius: 0.6, segments: 48, rings: 24}
    material: data/materials/pbr/dielectric_r80.material.yaml
    transform: {position: [2.25, 0.60, 0.0]}
  - name: dielectric_100
    mesh: {type: sphere, radius: 0.6, segments: 48, rings: 24}
    material: data/materials/pbr/dielectric_r100.material.yaml
    transform: {position: [3.75, 0.60, 0.0]}
