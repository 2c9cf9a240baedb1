schema: material/1
effect: data/effects/terrain.effect.yaml
parameters:
  amplitude: 1.5
  terrainSize: [16.0, 16.0]
  tessDistances: [2.0, 30.0, 2.0, 16.0]
  heightMap: data/textures/island_height.png
  colorMap: data/textures/island_color.png
