schema: material/1
effect: data/effects/lit.effect.yaml
description: Brick sphere - colour, normal, ambient occlusion and roughness maps.
parameters:
  diffuseColor: [1.0, 1.0, 1.0]
  specularPower: 24.0
  uvScale: 3.0
  useColorMap: true
  useNormalMap: true
  useAoMap: true
  useRoughnessMap: true
  colorMap: data/textures/brick_color.png
  normalMap: data/textures/brick_normal.png
  aoMap: data/textures/brick_ao.png
  roughnessMap: data/textures/brick_roughness.png
