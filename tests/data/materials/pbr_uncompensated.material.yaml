schema: material/1
description: The PBR material without multiple-scattering compensation (tests/gl/pbr_test.cpp).
effect: data/effects/pbr.effect.yaml
axes: {ENERGY_COMPENSATION: false}
