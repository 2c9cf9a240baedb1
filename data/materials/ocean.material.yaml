schema: material/1
effect: data/effects/ocean.effect.yaml
description: The seed's three waves plus two short ones; any count from 1 to 8 works.
parameters:
  waves:
    - [1.0, 0.25, 0.30, 16.0]
    - [0.55, 1.0, 0.18, 8.0]
    - [-0.45, 0.9, 0.10, 4.5]
    - [0.9, -0.5, 0.05, 2.3]
    - [-1.0, -0.2, 0.03, 1.4]
  waveShapes:
    - [0.55, 2.2, 0, 0]
    - [0.45, 1.6, 0, 0]
    - [0.35, 1.1, 0, 0]
    - [0.3, 0.8, 0, 0]
    - [0.25, 0.6, 0, 0]
  waveCount: 5
  tessDistances: [6.0, 90.0, 1.0, 20.0]
