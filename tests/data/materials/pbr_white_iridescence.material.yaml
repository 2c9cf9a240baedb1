schema: material/1
description: The PBR material with KHR_materials_iridescence on, for the furnace and film tests (tests/gl/pbr_test.cpp sets the values).
effect: data/effects/pbr.effect.yaml
axes: {IRIDESCENCE: true}
