// Exposure (EV100), a tone mapper chosen by the TONEMAP axis, the exact sRGB transfer curve (IEC 61966-2-1,
// not a 2.2 power), and a triangular dither of `dither` 8-bit steps before the target quantises, so smooth
// gradients (the sky) do not band. tests/gl/tonemap_test.cpp checks each curve against a CPU evaluation.
#include "tessera/post_common.glsl"
uniform sampler2D sceneColor;

// Stephen Hill's fit of the ACES RRT + sRGB ODT (with its input and output matrices).
vec3 tonemapAces(vec3 c) {
    const mat3 inputMatrix = mat3(0.59719, 0.07600, 0.02840, 0.35458, 0.90834, 0.13383, 0.04823, 0.01566, 0.83777);
    const mat3 outputMatrix = mat3(1.60475, -0.10208, -0.00327, -0.53108, 1.10813, -0.07276, -0.07367, -0.00605, 1.07602);
    c = inputMatrix * c;
    vec3 a = c * (c + 0.0245786) - 0.000090537;
    vec3 b = c * (0.983729 * c + 0.4329510) + 0.238081;
    return clamp(outputMatrix * (a / b), 0.0, 1.0);
}

// Khronos PBR Neutral (the Khronos 3D Commerce group's tone mapper for product renders, 2024).
vec3 tonemapNeutral(vec3 c) {
    const float startCompression = 0.8 - 0.04;
    const float desaturation = 0.15;
    float x = min(c.r, min(c.g, c.b));
    float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    c -= offset;
    float peak = max(c.r, max(c.g, c.b));
    if (peak < startCompression) return c;
    const float d = 1.0 - startCompression;
    float newPeak = 1.0 - d * d / (peak + d - startCompression);
    c *= newPeak / peak;
    float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
    return mix(c, vec3(newPeak), g);
}

// AgX (Troy Sobotka), base look: inset matrix, log2 encoding over [-12.47, 4.03] EV, the sigmoid as a
// polynomial, outset matrix; its output is display-encoded (2.2), returned linear.
vec3 tonemapAgx(vec3 c) {
    const mat3 inset = mat3(0.842479062253094, 0.0423282422610123, 0.0423756549057051, 0.0784335999999992, 0.878468636469772, 0.0784336,
                            0.0792237451477643, 0.0791661274605434, 0.879142973793104);
    const mat3 outset = mat3(1.19687900512017, -0.0528968517574562, -0.0529716355144438, -0.0980208811401368, 1.15190312990417,
                             -0.0980434501171241, -0.0990297440797205, -0.0989611768448433, 1.15107367264116);
    const float minEv = -12.47393, maxEv = 4.026069;
    c = inset * max(c, vec3(1e-10));
    c = clamp(log2(c), minEv, maxEv);
    c = (c - minEv) / (maxEv - minEv);
    vec3 x2 = c * c, x4 = x2 * x2;
    c = 15.5 * x4 * x2 - 40.14 * x4 * c + 31.96 * x4 - 6.868 * x2 * c + 0.4298 * x2 + 0.1191 * c - 0.00232;
    c = outset * c;
    return pow(clamp(c, 0.0, 1.0), vec3(2.2));
}

vec3 tessera_linearToSrgb(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

// Triangular noise in -1..1 from the pixel (deterministic: the same image every run).
float tessera_triangularNoise(ivec2 pixel) {
    uvec2 p = uvec2(pixel);
    uint h = p.x * 1973u + p.y * 9277u + 89173u;
    h = (h << 13u) ^ h;
    h = h * (h * h * 15731u + 789221u) + 1376312589u;
    uint h2 = h * 48271u;
    float a = float(h & 0xFFFFu) / 65535.0, b = float(h2 >> 16u) / 65535.0;
    return a + b - 1.0;
}

vec4 postMain(vec2 uv, ivec2 pixel) {
    vec3 hdr = tessera_sanitize(texture(sceneColor, uv).rgb);
    vec3 exposed = hdr / (1.2 * exp2(ev100));
#if TONEMAP == TONEMAP_NEUTRAL
    vec3 mapped = tonemapNeutral(exposed);
#elif TONEMAP == TONEMAP_AGX
    vec3 mapped = tonemapAgx(exposed);
#elif TONEMAP == TONEMAP_CLAMP
    vec3 mapped = clamp(exposed, 0.0, 1.0);
#else
    vec3 mapped = tonemapAces(exposed);
#endif
    vec3 encoded = tessera_linearToSrgb(mapped) + tessera_triangularNoise(pixel) * (dither / 255.0);
    return vec4(clamp(encoded, 0.0, 1.0), 1.0);
}
