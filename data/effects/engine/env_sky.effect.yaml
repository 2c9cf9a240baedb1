schema: effect/1
kind: post
description: The environment's source cube from the sky (shaders/engine/env_sky.comp), built by the renderer at load and when the sun moves.
stages:
  compute: shaders/engine/env_sky.comp
parameters:
  sunDirection: {type: vec3, default: [0.0, 1.0, 0.0], description: "towards the sun"}
  turbidity:    {type: float, default: 3.0, range: [1.7, 10.0]}
  groundAlbedo: {type: color, default: [0.3, 0.3, 0.3]}
  tint:         {type: color, default: [1.0, 1.0, 1.0], description: "colour times intensity"}
