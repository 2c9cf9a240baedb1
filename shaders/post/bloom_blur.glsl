// Bloom reference (the seed's): one direction of a separable Gaussian. `radius` is the blur size in taps
// (accurate but costly), `skip` samples every k-th texel (wider for free, less accurate).
#include "tessera/post_common.glsl"
uniform sampler2D source;
vec4 postMain(vec2 uv, ivec2 pixel) {
    ivec2 size = textureSize(source, 0);
    float sigma = max(1.0, float(radius) * 0.5);
    vec3 sum = vec3(0.0);
    float total = 0.0;
    for (int i = -radius; i <= radius; ++i) {
        float w = exp(-0.5 * float(i * i) / (sigma * sigma));
        ivec2 p = clamp(pixel + ivec2(direction) * i * max(skip, 1), ivec2(0), size - 1);
        sum += w * texelFetch(source, p, 0).rgb;
        total += w;
    }
    return vec4(sum / total, 1.0);
}
