schema: material/1
effect: tests/data/effects/world_normal.effect.yaml
description: Tests - the world-space normal of each pixel (skinning tests).
