schema: material/1
description: Base of the material row's gold spheres (glTF/Filament's measured gold, linear).
abstract: true
effect: data/effects/pbr.effect.yaml
parameters:
  baseColorFactor: [1.0, 0.766, 0.336, 1.0]
  metallicFactor: 1.0
