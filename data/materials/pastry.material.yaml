schema: material/1
effect: data/effects/lit.effect.yaml
description: The scanned pastry - its colour map comes from the model file's own material.
parameters:
  diffuseColor: [1.0, 1.0, 1.0]
  specularPower: 20.0
  smoothness: 0.25
