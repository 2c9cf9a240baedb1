schema: material/1
extends: stone_base.material.yaml
description: Temple stone - the stone base at the temple's texture scale.
parameters:
  uvScale: 0.35
