schema: effect/1
kind: post
extends: dof_gather.effect.yaml
description: Depth of field, the gather at half resolution (the default; dof_composite brings it back to full resolution).
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: shaders/post/dof_half.frag
  compute: shaders/post/dof_half.comp
