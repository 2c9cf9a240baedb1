schema: material/1
effect: data/effects/lit.effect.yaml
description: Varnished wood - colour and roughness maps under a clear coat.
parameters:
  diffuseColor: [1.0, 1.0, 1.0]
  specularPower: 16.0
  smoothness: 0.2
  clearcoat: 0.8
  clearcoatPower: 512.0
  useColorMap: true
  colorMap: data/textures/wood_color.png
