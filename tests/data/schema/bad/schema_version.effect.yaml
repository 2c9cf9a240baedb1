# a schema version this build does not know: at the version
schema: effect/7
stages: {vertex: shaders/surface/lit.vert, fragment: shaders/surface/lit.frag}
