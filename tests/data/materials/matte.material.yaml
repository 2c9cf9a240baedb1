schema: material/1
effect: data/effects/lit.effect.yaml
description: Tests - a matte grey (Lambert only), so a CPU ray cast predicts every pixel from the light formulas.
parameters:
  diffuseColor: [0.8, 0.8, 0.8]
  smoothness: 0.0
