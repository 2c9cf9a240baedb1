schema: effect/1
kind: post
description: >
  GPU-driven submission (engine/render render_world.cpp): one work group per batch tests its objects' world
  boxes against a view's frustum, writes the visible ones' indices in draw order (a prefix sum, so the order is
  the CPU path's) and the batch's indirect draw command.
stages:
  compute: shaders/engine/cull_objects.comp
parameters:
  cullMatrix:   {type: mat4, default: [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], description: "the view's clip matrix"}
  cullOn:       {type: int, default: 1, range: [0, 1]}
  batchTable:   {type: int, default: 0, range: [0, 16777216], description: "where the batch table starts in the instance ring"}
  firstCommand: {type: int, default: 0, range: [0, 16777216], description: "the first batch's command"}
