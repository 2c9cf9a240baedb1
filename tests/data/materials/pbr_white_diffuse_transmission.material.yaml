schema: material/1
description: The PBR material, white, with KHR_materials_diffuse_transmission and KHR_materials_iridescence on, for the furnace test (tests/gl/pbr_test.cpp sets the values).
effect: data/effects/pbr.effect.yaml
axes: {DIFFUSE_TRANSMISSION: true, IRIDESCENCE: true}
