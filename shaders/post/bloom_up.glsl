// Bloom fast path, up: this level blended with a 3x3 tent upsample of the level below. Both fields carry
// the same energy, so a weighted mean keeps the total (tested against the Gaussian reference).
#include "tessera/post_common.glsl"
uniform sampler2D base;
uniform sampler2D smaller;
vec4 postMain(vec2 uv, ivec2 pixel) {
    vec2 texel = 1.0 / vec2(textureSize(smaller, 0));
    vec3 s = vec3(0.0);
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) s += texture(smaller, uv + vec2(x, y) * texel).rgb * float((2 - abs(x)) * (2 - abs(y)));
    s /= 16.0;
    vec3 b = texture(base, uv).rgb;
    return vec4(mix(b, s, spread), 1.0);
}
