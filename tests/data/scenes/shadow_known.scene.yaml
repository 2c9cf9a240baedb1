schema: scene/1
description: Known-answer shadow test - one light (its type is switched by the test) above a box over a floor.
pipeline: tests/data/pipelines/hdr.pipeline.yaml
camera: {position: [0.0, 9.0, 6.0], target: [0.0, 0.0, 0.0], fov: 60}
ambient: [0.1, 0.1, 0.1]
lights:
  - {name: key, type: directional, position: [0, 6, 0], direction: [0, -1, 0], color: [1, 1, 1], power: 2, range: 20, attenuation: [1, 0, 0], inner_angle: 50, outer_angle: 70, shadow: {size: 512, depth_bias: 0.01, pcf_radius: 1}}
objects:
  - {name: floor, mesh: {type: box, size: [12, 0.2, 12]}, material: data/materials/white_plastic.material.yaml, transform: {position: [0, -0.1, 0]}}
  - {name: occluder, mesh: {type: box, size: [2, 0.4, 2]}, material: data/materials/white_plastic.material.yaml, transform: {position: [0, 3, 0]}}
