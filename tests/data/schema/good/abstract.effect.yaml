schema: effect/1
abstract: true
description: A base with no stages of its own.
state: {cull: front}
parameters:
  gain: {type: float, default: 0.5}
