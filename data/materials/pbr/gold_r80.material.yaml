schema: material/1
extends: data/materials/pbr/gold_base.material.yaml
parameters:
  roughnessFactor: 0.8
