schema: material/1
effect: data/effects/lit.effect.yaml
description: Values of every kind.
parameters:
  diffuseColor: [0.2, 0.4, 0.6]
  smoothness: 0.25
  useColorMap: true
  colorMap: data/textures/brick_color.png
axes: {DEBUG_VIEW: normal}
