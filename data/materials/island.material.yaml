schema: material/1
effect: data/effects/terrain.effect.yaml
parameters:
  amplitude: 6.0
  terrainSize: [96.0, 96.0]
  tessDistances: [10.0, 120.0, 1.0, 24.0]
  heightMap: data/textures/island_height.png
  colorMap: data/textures/island_color.png
  smoothing: true
  smoothRadius: 2
