schema: material/1
effect: data/effects/lit.effect.yaml
description: Tests - a high-contrast checker (the engine's builtin 'missing' texture), for blur measurements.
parameters:
  diffuseColor: [1.0, 1.0, 1.0]
  smoothness: 0.0
  useColorMap: true
  colorMap: missing
