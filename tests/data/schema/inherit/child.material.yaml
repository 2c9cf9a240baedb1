schema: material/1
extends: base.material.yaml
parameters:
  smoothness: 2.0
