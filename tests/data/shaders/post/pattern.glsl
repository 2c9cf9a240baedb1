// Test input for the post chain: a grey field below the bloom threshold, one very bright pixel, one pixel just
// under the threshold, and (mode 1) pixels of +inf, NaN and 1e30 to check the chain stays finite.
vec4 postMain(vec2 uv, ivec2 pixel) {
    if (pixel == ivec2(brightPixel)) return vec4(vec3(brightValue), 1.0);
    if (pixel == ivec2(dimPixel)) return vec4(vec3(dimValue), 1.0);
    if (mode == 1) {
        if (pixel == ivec2(brightPixel) + ivec2(7, 3)) return vec4(intBitsToFloat(0x7f800000));   // +inf
        if (pixel == ivec2(brightPixel) + ivec2(-5, 9)) return vec4(intBitsToFloat(0x7fc00000));  // NaN
        if (pixel == ivec2(brightPixel) + ivec2(3, -8)) return vec4(1e30);
    }
    return vec4(vec3(background), 1.0);
}
