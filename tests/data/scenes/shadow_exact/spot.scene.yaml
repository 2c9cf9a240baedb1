schema: scene/1
description: >
  Exact-answer shadows, spot light: thin plates hovering 0.05, 0.1, 0.2, 0.4 and 0.8 m above a floor about
  6.7 m from the light (the temple's spot distance). The test copies the temple's spot shadow settings onto
  this light; a CPU ray cast gives every pixel.
pipeline: tests/data/pipelines/hdr.pipeline.yaml
camera: {position: [3.2, 1.3, 0.0], target: [0.0, 0.1, 0.0], fov: 45}
ambient: [0.1, 0.1, 0.1]
lights:
  - {name: spot, type: spot, position: [-2.5, 6.2, 0.0], direction: [2.5, -6.2, 0.0], color: [1, 1, 1], power: 3.0,
     attenuation: [1.0, 0.0, 0.04], range: 14.0, inner_angle: 22, outer_angle: 34, shadow: {size: 1024}}
objects:
  - {name: floor, mesh: {type: box, size: [8, 0.2, 8]}, material: tests/data/materials/matte.material.yaml, transform: {position: [0, -0.1, 0]}}
  - {name: plate 0.05, mesh: {type: box, size: [0.3, 0.02, 0.3]}, material: tests/data/materials/matte.material.yaml, transform: {position: [0, 0.06, -0.9]}}
  - {name: plate 0.1, mesh: {type: box, size: [0.3, 0.02, 0.3]}, material: tests/data/materials/matte.material.yaml, transform: {position: [0, 0.11, -0.45]}}
  - {name: plate 0.2, mesh: {type: box, size: [0.3, 0.02, 0.3]}, material: tests/data/materials/matte.material.yaml, transform: {position: [0, 0.21, 0.0]}}
  - {name: plate 0.4, mesh: {type: box, size: [0.3, 0.02, 0.3]}, material: tests/data/materials/matte.material.yaml, transform: {position: [0, 0.41, 0.45]}}
  - {name: plate 0.8, mesh: {type: box, size: [0.3, 0.02, 0.3]}, material: tests/data/materials/matte.material.yaml, transform: {position: [0, 0.81, 0.9]}}
