schema: material/1
effect: tests/data/effects/world_position.effect.yaml
description: Tests - the world position of each pixel (skinning tests).
