schema: effect/1
kind: post
description: >
  Clustered lighting (engine/render light_clusters.cpp): one invocation per cluster of the camera's view lists
  the point and spot lights whose volume touches it, in scene order, for every lit effect to loop over
  (shaders/include/tessera/lights.glsl).
stages:
  compute: shaders/engine/cluster_lights.comp
