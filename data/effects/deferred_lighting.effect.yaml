schema: effect/1
kind: post
description: >
  Deferred lighting in compute (issue #17; shaders/post/deferred_lighting.comp): the lights and the environment of
  tessera_pbrShade for every pixel a `gbuffer` variant wrote, added to the scene pass's target (which holds those
  pixels' emission). A pipeline runs it after a scene pass with a `gbuffer:` list (data/pipelines/forward.pipeline.yaml,
  switch `deferred`), reading that pass's target and depth, and writing the same target.
stages:
  compute: shaders/post/deferred_lighting.comp
parameters:
  sceneColor: {type: texture2d, default: black}
  sceneDepth: {type: texture2d, default: white}
  gbuffer0: {type: texture2d, default: black}
  gbuffer1: {type: texture2d, default: black}
  gbuffer2: {type: texture2d, default: black}
