schema: material/1
description: The uncompensated PBR material with a clear coat (tests/gl/pbr_test.cpp sets the factors).
effect: data/effects/pbr.effect.yaml
axes: {ENERGY_COMPENSATION: false, CLEARCOAT: true}
parameters: {clearcoatFactor: 1.0}
