schema: effect/1
kind: post
description: The PBR material's split-sum DFG table and its sheen albedo (shaders/engine/dfg_lut.comp), built by the renderer once at load.
stages:
  compute: shaders/engine/dfg_lut.comp
