# a define name that is no GLSL identifier: at the name
schema: effect/1
stages: {vertex: shaders/surface/lit.vert, fragment: shaders/surface/lit.frag}
defines: {MY-DEFINE: 1}
