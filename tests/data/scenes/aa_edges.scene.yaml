schema: scene/1
description: >
  Tests - silhouettes for anti-aliasing: a tilted box, a sphere and a thin rod, lit and dark against a bright
  background, seen so edges run at every angle. tests/gl/antialiasing_test.cpp renders it with and without MSAA
  and against a 4x supersampled reference.
pipeline: tests/data/pipelines/hdr.pipeline.yaml
camera: {position: [0.0, 1.2, 5.0], target: [0.0, 0.6, 0.0], fov: 45}
ambient: [0.05, 0.05, 0.05]
lights:
  - {name: sun, type: directional, direction: [-0.4, -1.0, -0.5], color: [1.0, 1.0, 1.0], power: 2.0}
objects:
  - name: backdrop
    mesh: {type: box, size: [12.0, 6.0, 0.1]}
    material: tests/data/materials/matte.material.yaml
    transform: {position: [0.0, 1.0, -3.0]}
  - name: box
    mesh: {type: box, size: [1.0, 1.0, 1.0]}
    material: data/materials/red_plastic.material.yaml
    transform: {position: [-1.2, 0.7, 0.0], rotation: [20.0, 35.0, 10.0]}
  - name: ball
    mesh: {type: sphere, radius: 0.6, segments: 48, rings: 24}
    material: data/materials/red_plastic.material.yaml
    transform: {position: [1.1, 0.7, 0.2]}
  - name: rod
    mesh: {type: cylinder, radius: 0.03, height: 2.5}
    material: data/materials/red_plastic.material.yaml
    transform: {position: [0.0, 0.8, 0.5], rotation: [0.0, 0.0, 60.0]}
