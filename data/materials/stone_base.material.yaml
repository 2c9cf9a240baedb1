schema: material/1
abstract: true
effect: data/effects/lit.effect.yaml
description: >
  Base of the temple's stone - colour and normal maps, matte. Abstract: materials extend it
  (stone.material.yaml) and set what differs, such as the texture scale.
parameters:
  diffuseColor: [1.0, 0.97, 0.92]
  specularPower: 12.0
  smoothness: 0.08
  useColorMap: true
  useNormalMap: true
  normalStrength: 0.8
  colorMap: data/textures/stone_color.png
  normalMap: data/textures/stone_normal.png
