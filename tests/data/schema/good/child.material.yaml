schema: material/1
extends: plain.material.yaml
parameters:
  smoothness: 0.75
