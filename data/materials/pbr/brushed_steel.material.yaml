schema: material/1
description: >
  Steel for the temple's metal sphere (the PBR effect): iron's reflectance (glTF/Filament's measured values,
  linear), fairly rough. The seed's anisotropic Heidrich-Seidel version stays in
  data/materials/brushed_metal.material.yaml.
effect: data/effects/pbr.effect.yaml
parameters:
  baseColorFactor: [0.56, 0.57, 0.58, 1.0]
  metallicFactor: 1.0
  roughnessFactor: 0.3
