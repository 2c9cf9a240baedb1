schema: material/1
effect: data/effects/lit.effect.yaml
description: Plain white - where the red, green and blue spotlights add up.
parameters:
  diffuseColor: [0.9, 0.9, 0.9]
  specularPower: 48.0
  smoothness: 0.3
