# patch_vertices out of range: at the value
schema: effect/1
stages: {vertex: shaders/surface/lit.vert, fragment: shaders/surface/lit.frag}
patch_vertices: 40
