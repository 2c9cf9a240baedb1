schema: material/1
abstract: true
effect: data/effects/lit.effect.yaml
parameters:
  smoothness: 0.5
