schema: material/1
extends: data/materials/ocean.material.yaml
description: Tests - the temple's ocean, fully covering (no background shows through it).
parameters:
  minAlpha: 1.0
