schema: effect/1
kind: post
description: Spherical harmonics (bands 0-2) of the environment's source cube (shaders/engine/env_sh.comp).
stages:
  compute: shaders/engine/env_sh.comp
parameters:
  level: {type: float, default: 0.0, range: [0.0, 16.0], description: "source mip level it reads"}
