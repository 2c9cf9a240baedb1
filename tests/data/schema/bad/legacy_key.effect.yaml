# an effect/1 stage key in an effect/0 file: at the key
schema: effect/0
shaders: {vertex: shaders/surface/lit.vert, fs: shaders/surface/lit.frag}
