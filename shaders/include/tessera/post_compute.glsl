// Compute form of a post stage: the same body, dispatched in 8x8 groups over the output target, written
// through an image whose format the engine passes as TESSERA_OUTPUT_FORMAT (the target's format).
#ifndef TESSERA_OUTPUT_FORMAT
#define TESSERA_OUTPUT_FORMAT rgba16f
#endif
layout(local_size_x = 8, local_size_y = 8) in;
layout(TESSERA_OUTPUT_FORMAT) writeonly uniform image2D tessera_output;
void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(tessera_output);
    if (pixel.x >= size.x || pixel.y >= size.y) return;
    imageStore(tessera_output, pixel, postMain((vec2(pixel) + 0.5) / vec2(size), pixel));
}
