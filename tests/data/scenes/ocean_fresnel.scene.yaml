schema: scene/1
description: >
  Still water to the horizon under a uniform environment, seen from 2 m up: every pixel below the horizon is
  Schlick's Fresnel of its own view angle times the environment (tests/gl/terrain_test.cpp). The far plane is at
  20 m, so most of the water lies past it (depth clamp), on a grid whose cells grow to 8 km out.
pipeline: tests/data/pipelines/hdr.pipeline.yaml
camera: {position: [0.0, 2.0, 0.0], target: [0.0, 1.2, -20.0], fov: 60, near: 0.1, far: 20}
environment: {color: [1.0, 0.8, 0.6], intensity: 1.0, size: 16}
objects:
  - name: sea
    mesh: {type: patch_grid, size: [16000.0, 16000.0], cells: [64, 64], growth: 1.2}
    material: tests/data/materials/still_water.material.yaml
