schema: material/1
extends: tests/data/materials/matte.material.yaml
description: Tests - black Lambert.
parameters:
  diffuseColor: [0.0, 0.0, 0.0]
