schema: scene/1
description: >
  glTF assets placed in a scene file: two copies of the generated lantern (data/models/lantern.gltf: a node
  tree, a swinging arm, a point light on its globe), one retuned by material name - its iron painted green and
  its globe a material file - and the pastry as glTF, under the sky. Every node, material and light comes from
  the files; the objects only place them.
pipeline: data/pipelines/forward.pipeline.yaml
camera: {position: [0.0, 1.6, 4.6], target: [0.0, 0.8, 0.0], fov: 45}
ambient: [0.0, 0.0, 0.0]
environment: {sky: {turbidity: 3.0, ground: [0.3, 0.28, 0.25]}, intensity: 0.3}
lights:
  - name: sun
    type: directional
    direction: [-0.4, -0.6, -0.7]
    color: [1.0, 0.96, 0.9]
    power: 2.0
    shadow: {size: 1024, depth_bias: 0.01, slope_bias: 1.5, pcf_radius: 1}
objects:
  - name: floor
    mesh: {type: box, size: [8.0, 0.2, 6.0]}
    material: data/materials/stone.material.yaml
    transform: {position: [0.0, -0.1, 0.0]}
  - name: lantern
    model: data/models/lantern.gltf
    transform: {position: [-1.2, 0.0, 0.0]}
  - name: painted lantern
    model:
      file: data/models/lantern.gltf
      animation: none
      materials:
        Iron: {baseColorFactor: [0.1, 0.35, 0.15, 1.0], metallicFactor: 0.0, roughnessFactor: 0.35}
        Glow: data/materials/pbr/gold_r20.material.yaml
    transform: {position: [1.2, 0.0, 0.0], rotation: [0, -30, 0], scale: 1.2}
  - name: pastry
    model: data/models/pastry.gltf
    transform: {position: [0.0, 0.25, 0.8], rotation: [0, 20, 0], scale: 0.6}
