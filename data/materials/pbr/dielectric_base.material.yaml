schema: material/1
description: Base of the material row's dielectric spheres (data/scenes/materials.scene.yaml); each file sets a roughness.
abstract: true
effect: data/effects/pbr.effect.yaml
parameters:
  baseColorFactor: [0.8, 0.12, 0.08, 1.0]
  metallicFactor: 0.0
