schema: material/1
effect: data/effects/lit.effect.yaml
description: Brushed metal - Heidrich-Seidel anisotropic highlight along the brushing direction, metallic.
parameters:
  diffuseColor: [0.85, 0.86, 0.88]
  specularColor: [1.0, 1.0, 1.0]
  specularPower: 96.0
  smoothness: 0.9
  anisotropy: 0.85
  metallic: 0.8
  useColorMap: true
  useRoughnessMap: true
  colorMap: data/textures/metal_color.png
  roughnessMap: data/textures/metal_roughness.png
