schema: scene/1
description: >
  A wall that fills the view, lit by a sun and a point light with shadows and by the sky: the benchmark of one
  material's cost per pixel against another's (bench --compare material=A,B).
pipeline: data/pipelines/forward.pipeline.yaml
camera: {position: [0.0, 0.0, 4.0], target: [0.0, 0.0, 0.0], fov: 60}
ambient: [0.0, 0.0, 0.0]
environment: {sky: {turbidity: 3.0}, intensity: 0.3}
lights:
  - {name: sun, type: directional, direction: [-0.3, -0.5, -0.8], color: [1.0, 0.95, 0.9], power: 2.5, shadow: {size: 1024, pcf_radius: 1}}
  - {name: lamp, type: point, position: [1.0, 0.5, 2.0], color: [1.0, 0.8, 0.6], power: 3.0, range: 8.0, shadow: {size: 512, pcf_radius: 1}}
objects:
  - name: wall
    mesh: {type: box, size: [12.0, 8.0, 0.5]}
    material: data/materials/pbr/brick.material.yaml
