schema: scene/1
description: Red, green and blue shadowed spots overlapping on a floor around a sphere that shadows each of them.
pipeline: tests/data/pipelines/hdr.pipeline.yaml
camera: {position: [0.0, 7.0, 6.0], target: [0.0, 0.0, 0.0], fov: 60}
ambient: [0.0, 0.0, 0.0]
lights:
  - {name: red, type: spot, position: [-2.0, 5.0, 0.0], direction: [2.0, -5.0, 0.0], color: [1, 0, 0], power: 6, attenuation: [1, 0, 0.02], range: 12, inner_angle: 40, outer_angle: 60, shadow: {size: 512, depth_bias: 0.01}}
  - {name: green, type: spot, position: [0.0, 5.0, -2.0], direction: [0.0, -5.0, 2.0], color: [0, 1, 0], power: 6, attenuation: [1, 0, 0.02], range: 12, inner_angle: 40, outer_angle: 60, shadow: {size: 512, depth_bias: 0.01}}
  - {name: blue, type: spot, position: [2.0, 5.0, 0.0], direction: [-2.0, -5.0, 0.0], color: [0, 0, 1], power: 6, attenuation: [1, 0, 0.02], range: 12, inner_angle: 40, outer_angle: 60, shadow: {size: 512, depth_bias: 0.01}}
objects:
  - {name: floor, mesh: {type: box, size: [10, 0.2, 10]}, material: data/materials/white_plastic.material.yaml, transform: {position: [0, -0.1, 0]}}
  - {name: ball, mesh: {type: sphere, radius: 0.8}, material: data/materials/white_plastic.material.yaml, transform: {position: [0, 1.2, 0]}}
