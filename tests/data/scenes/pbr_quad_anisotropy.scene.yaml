schema: scene/1
description: A flat square facing +Z under a directional and a point light, for the CPU reference of the PBR BRDF with KHR_materials_anisotropy.
pipeline: tests/data/pipelines/hdr.pipeline.yaml
camera: {position: [0.0, 0.0, 3.0], target: [0.0, 0.0, 0.0], fov: 60}
ambient: [0.0, 0.0, 0.0]
lights:
  - {name: key, type: directional, direction: [-0.3, -0.4, -1.0], color: [1.0, 0.9, 0.8], power: 1.5}
  - {name: fill, type: point, position: [1.0, 0.5, 1.5], color: [0.6, 0.7, 1.0], power: 2.0, attenuation: [1.0, 0.3, 0.2], range: 6.0}
objects:
  - name: quad
    mesh: {type: box, size: [4.0, 4.0, 0.01]}
    material: tests/data/materials/pbr_anisotropy.material.yaml
    transform: {position: [0.0, 0.0, 0.0]}
