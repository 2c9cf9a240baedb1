schema: material/1
effect: data/effects/ocean.effect.yaml
description: Tests - water with no waves, no body colour and no foam, fully covering (only its Fresnel reflection shows).
parameters:
  waves: [[1.0, 0.0, 0.0, 10.0]]
  waveCount: 1
  deepColor: [0.0, 0.0, 0.0]
  shallowColor: [0.0, 0.0, 0.0]
  minAlpha: 1.0
  foamJacobian: [-0.5, -1.0]
  roughness: 0.0
