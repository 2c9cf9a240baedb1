// Compute form of a post stage: the same body, dispatched in 8x8 groups over the output target, written
// through `tessera_output`, which the engine declares before the stage's code with the target's format
// (effect.cpp; like the Material block, no shader declares it).
layout(local_size_x = 8, local_size_y = 8) in;
void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(tessera_output);
    if (pixel.x >= size.x || pixel.y >= size.y) return;
    imageStore(tessera_output, pixel, postMain((vec2(pixel) + 0.5) / vec2(size), pixel));
}
