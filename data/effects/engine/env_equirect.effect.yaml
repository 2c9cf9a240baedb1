schema: effect/1
kind: post
description: The environment's source cube from an equirectangular HDR image (shaders/engine/env_equirect.comp).
stages:
  compute: shaders/engine/env_equirect.comp
parameters:
  rotation: {type: float, default: 0.0, description: "radians about +Y"}
  tint:     {type: color, default: [1.0, 1.0, 1.0], description: "colour times intensity"}
