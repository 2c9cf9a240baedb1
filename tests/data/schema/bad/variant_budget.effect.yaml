# a variant budget of zero: at the value
schema: effect/1
stages: {vertex: shaders/surface/lit.vert, fragment: shaders/surface/lit.frag}
variant_budget: 0
