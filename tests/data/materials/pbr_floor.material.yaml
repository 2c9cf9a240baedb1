schema: material/1
description: Tests - a grey dielectric of the PBR material without multiple-scattering compensation, so the CPU sum of tests/gl/deferred_test.cpp predicts every pixel from the glTF BRDF and the light formulas.
effect: data/effects/pbr.effect.yaml
axes: {ENERGY_COMPENSATION: false}
parameters:
  baseColorFactor: [0.8, 0.8, 0.8, 1.0]
  metallicFactor: 0.0
  roughnessFactor: 0.45
