# a concrete effect without stages: at the root
schema: effect/1
state: {cull: back}
