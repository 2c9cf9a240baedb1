schema: scene/1
description: >
  Exact-answer shadows, point light: a closed room lit by a bulb 0.4 m from two walls, so those walls are
  seen by the light at grazing angles, and a box on the floor casting a shadow. The test switches the PCF
  radius and the cube method; a CPU ray cast gives every pixel.
pipeline: tests/data/pipelines/hdr.pipeline.yaml
camera: {position: [-2.4, 1.7, 2.4], target: [1.2, 1.1, -1.6], fov: 70}
ambient: [0.1, 0.1, 0.1]
lights:
  - {name: bulb, type: point, position: [2.6, 2.3, -2.6], color: [1, 1, 1], power: 1.2, attenuation: [1.0, 0.0, 0.05], range: 20,
     shadow: {size: 512, depth_bias: 0.01, pcf_radius: 1}}
objects:
  - {name: floor, mesh: {type: box, size: [6.4, 0.2, 6.4]}, material: tests/data/materials/matte.material.yaml, transform: {position: [0, -0.1, 0]}}
  - {name: ceiling, mesh: {type: box, size: [6.4, 0.2, 6.4]}, material: tests/data/materials/matte.material.yaml, transform: {position: [0, 3.1, 0]}}
  - {name: wall +x, mesh: {type: box, size: [0.2, 3.0, 6.0]}, material: tests/data/materials/matte.material.yaml, transform: {position: [3.1, 1.5, 0]}}
  - {name: wall -x, mesh: {type: box, size: [0.2, 3.0, 6.0]}, material: tests/data/materials/matte.material.yaml, transform: {position: [-3.1, 1.5, 0]}}
  - {name: wall +z, mesh: {type: box, size: [6.4, 3.0, 0.2]}, material: tests/data/materials/matte.material.yaml, transform: {position: [0, 1.5, 3.1]}}
  - {name: wall -z, mesh: {type: box, size: [6.4, 3.0, 0.2]}, material: tests/data/materials/matte.material.yaml, transform: {position: [0, 1.5, -3.1]}}
  - {name: crate, mesh: {type: box, size: [0.8, 0.8, 0.8]}, material: tests/data/materials/matte.material.yaml, transform: {position: [0.6, 0.4, -0.8], rotation: [0, 30, 0]}}
  - {name: shelf, mesh: {type: box, size: [1.2, 0.04, 0.5]}, material: tests/data/materials/matte.material.yaml, transform: {position: [2.7, 1.2, 0.2]}}
