schema: scene/1
description: >
  Tests - dof_lens.scene.yaml through the half-resolution gather and its composite.
  Tests - a white and a black wall side by side at 20 m, seen through a 68 mm lens (fov 20 on a full-frame
  sensor) at f/0.5 focused at 5 m: the edge between them is blurred by the thin lens's circle of confusion.
pipeline: tests/data/pipelines/dof_half_probe.pipeline.yaml
camera: {position: [0.0, 0.0, 0.0], target: [0.0, 0.0, -1.0], fov: 20, near: 0.1, far: 100, focus_distance: 5.0, aperture: 0.5}
ambient: [1.0, 1.0, 1.0]
objects:
  - {name: white wall, mesh: {type: box, size: [20.0, 20.0, 0.1]}, material: tests/data/materials/white_matte.material.yaml, transform: {position: [-10.0, 0.0, -20.05]}}
  - {name: black wall, mesh: {type: box, size: [20.0, 20.0, 0.1]}, material: tests/data/materials/black_matte.material.yaml, transform: {position: [10.0, 0.0, -20.05]}}
