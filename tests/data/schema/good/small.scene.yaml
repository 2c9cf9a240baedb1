schema: scene/1
pipeline: tests/data/pipelines/flat.pipeline.yaml
camera: {position: [0, 2, 6], target: [0, 0, 0], fov: 50, near: 0.1, far: 100}
ambient: [0.1, 0.1, 0.1]
lights:
  - {name: sun, type: directional, direction: [-0.5, -1, -0.3], color: [1, 1, 1], power: 2, shadow: {size: 512, bias: 0.002, pcf_radius: 1}}
  - {name: lamp, type: point, position: [1, 2, 1], range: 8, shadow: false}
objects:
  - {name: ball, mesh: {type: sphere, radius: 1, segments: 24, rings: 12}, material: data/materials/red_plastic.material.yaml, transform: {position: [0, 1, 0], scale: 1.5}}
  - {name: box, mesh: box, material: data/materials/red_plastic.material.yaml, transform: {scale: [1, 2, 1]}, cast_shadows: false}
