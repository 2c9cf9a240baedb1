schema: material/1
description: The uncompensated PBR material with KHR_materials_diffuse_transmission on (tests/gl/pbr_test.cpp sets the values).
effect: data/effects/pbr.effect.yaml
axes: {ENERGY_COMPENSATION: false, DIFFUSE_TRANSMISSION: true}
