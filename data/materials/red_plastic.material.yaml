schema: material/1
effect: data/effects/lit.effect.yaml
parameters:
  diffuseColor: [0.75, 0.12, 0.08]
  specularPower: 64.0
  smoothness: 0.6
