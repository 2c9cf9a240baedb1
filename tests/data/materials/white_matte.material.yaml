schema: material/1
extends: tests/data/materials/matte.material.yaml
description: Tests - white Lambert.
parameters:
  diffuseColor: [1.0, 1.0, 1.0]
