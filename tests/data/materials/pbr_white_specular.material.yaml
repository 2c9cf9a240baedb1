schema: material/1
description: The PBR material, white, with KHR_materials_ior / KHR_materials_specular on, for the furnace test (tests/gl/pbr_test.cpp sets the values).
effect: data/effects/pbr.effect.yaml
axes: {SPECULAR: true}
