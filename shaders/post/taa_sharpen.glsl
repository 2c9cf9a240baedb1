// Temporal anti-aliasing, the sharpening step: the resolve's averaging over jittered frames and its resampling of
// the history soften the image a little; this adds back `sharpness` of the difference from the 4-neighbour mean
// (an unsharp mask), on the image later passes read. The history keeps the unsharpened resolve, so sharpening is
// never fed back. Writes alpha 1 (the resolve's alpha is its view depth); `encode` 1: sRGB-encoded, for a resolve
// that ran on the tone-mapped image.
#include "tessera/post_common.glsl"
uniform sampler2D sceneColor;

vec4 postMain(vec2 interpolatedUv, ivec2 pixel) {
    ivec2 size = textureSize(sceneColor, 0);
    vec3 c = texelFetch(sceneColor, pixel, 0).rgb;
    vec3 n = texelFetch(sceneColor, clamp(pixel + ivec2(0, 1), ivec2(0), size - 1), 0).rgb;
    vec3 s = texelFetch(sceneColor, clamp(pixel - ivec2(0, 1), ivec2(0), size - 1), 0).rgb;
    vec3 e = texelFetch(sceneColor, clamp(pixel + ivec2(1, 0), ivec2(0), size - 1), 0).rgb;
    vec3 w = texelFetch(sceneColor, clamp(pixel - ivec2(1, 0), ivec2(0), size - 1), 0).rgb;
    // Never below the darkest neighbour's half: no dark halos round bright edges.
    vec3 sharpened = c + sharpness * (c - 0.25 * (n + s + e + w));
    sharpened = max(sharpened, 0.5 * min(min(min(n, s), min(e, w)), c));
    // Back to the display's encoding when the resolve ran on the tone-mapped image.
    if (encode > 0.5) sharpened = mix(sharpened * 12.92, 1.055 * pow(sharpened, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), sharpened));
    return vec4(sharpened, 1.0);
}
