schema: effect/0
description: The legacy spelling of the stages, read through the effect/0 migration; the rest comes from lit.
extends: data/effects/lit.effect.yaml
shaders: {vs: shaders/surface/lit.vert, fs: shaders/surface/lit.frag}
passes:
  shadow: {shaders: {fs: shaders/engine/shadow_depth.frag}}
