schema: material/1
description: The PBR material, white, for the furnace test (tests/gl/pbr_test.cpp sets metal and roughness).
effect: data/effects/pbr.effect.yaml
