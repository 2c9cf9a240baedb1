schema: material/1
effect: data/effects/lit.effect.yaml
description: Temple stone - colour and normal maps, matte.
parameters:
  diffuseColor: [1.0, 0.97, 0.92]
  specularPower: 12.0
  smoothness: 0.08
  uvScale: 0.35
  useColorMap: true
  useNormalMap: true
  normalStrength: 0.8
  colorMap: data/textures/stone_color.png
  normalMap: data/textures/stone_normal.png
