schema: scene/1
description: >
  The PBR material row of materials.scene.yaml under the generated HDR environment
  (data/environments/studio_sky.hdr: sky, ground, a light panel and a small bright sun), turned 40 degrees so
  the panel shows in the spheres, and a sun light along the image's sun.
pipeline: data/pipelines/forward.pipeline.yaml
camera: {position: [0.0, 1.5, 8.5], target: [0.0, 1.2, 0.0], fov: 45, focus_distance: 8.5}
ambient: [0.0, 0.0, 0.0]
environment: {image: data/environments/studio_sky.hdr, intensity: 0.5, rotation: 40}
lights:
  - name: sun
    type: directional
    direction: [-0.807, -0.574, -0.142]
    color: [1.0, 0.96, 0.9]
    power: 1.5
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
