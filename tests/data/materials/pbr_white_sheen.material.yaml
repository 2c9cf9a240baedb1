schema: material/1
description: The PBR material, white, with a white KHR_materials_sheen, for the furnace test (tests/gl/pbr_test.cpp sets the roughnesses).
effect: data/effects/pbr.effect.yaml
axes: {SHEEN: true}
parameters: {metallicFactor: 0.0, sheenColorFactor: [1.0, 1.0, 1.0]}
