schema: scene/1
description: White furnace - a white sphere inside a uniform white environment of radiance 1, nothing else; its material has KHR_materials_iridescence on.
pipeline: tests/data/pipelines/hdr.pipeline.yaml
camera: {position: [0.0, 0.0, 3.0], target: [0.0, 0.0, 0.0], fov: 45}
ambient: [0.0, 0.0, 0.0]
environment: {color: [1.0, 1.0, 1.0], intensity: 1.0}
objects:
  - name: ball
    mesh: {type: sphere, radius: 1.0, segments: 96, rings: 48}
    material: tests/data/materials/pbr_white_iridescence.material.yaml
    transform: {position: [0.0, 0.0, 0.0]}
