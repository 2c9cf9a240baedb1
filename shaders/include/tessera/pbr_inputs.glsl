// What the PBR material's fragment stages read: the vertex stage's outputs, the textures, and the base
// colour with its alpha (texture through its transform, vertex colour), shared by the forward stage and the
// depth stages' alpha test.
#ifndef TESSERA_PBR_INPUTS_GLSL
#define TESSERA_PBR_INPUTS_GLSL
#include "tessera/texture_transform.glsl"

uniform sampler2D baseColorTexture;
in vec2 uv0;
in vec2 uv1;
in vec4 vertexColor;

// A texture's coordinates: its set, then its KHR_texture_transform.
vec2 tessera_pbrUv(int set, vec4 offsetScale, float rotation) { return tessera_textureTransform(set == 1 ? uv1 : uv0, offsetScale, rotation); }

vec4 tessera_pbrBaseColor() {
    vec4 base = baseColorFactor;
#if HAS_BASE_COLOR_TEXTURE
    base *= texture(baseColorTexture, tessera_pbrUv(baseColorUvSet, baseColorUvTransform, baseColorUvRotation));
#endif
#if HAS_VERTEX_COLOR
    base *= vertexColor;
#endif
    return base;
}

// Mask mode: a fragment whose alpha is below the cutoff is not there (in every pass, shadows included).
void tessera_pbrAlphaTest(float alpha) {
#if ALPHA_MODE == ALPHA_MODE_MASK
    if (alpha < alphaCutoff) discard;
#endif
}

// Mask mode in the forward pass. With alpha_to_coverage in the draw state (TESSERA_ALPHA_TO_COVERAGE: glTF's MASK
// materials have it) on a multisampled target, the alpha sharpened to a one-pixel ramp around the cutoff (its distance from the cutoff in pixels, by the screen gradient) is the
// share of samples covered, so a cut-out edge is anti-aliased as a silhouette is. On one sample, or without it, the
// alpha test of the other passes. Returns the alpha to write.
float tessera_pbrMaskCoverage(float alpha) {
#if ALPHA_MODE == ALPHA_MODE_MASK
#if defined(TESSERA_ALPHA_TO_COVERAGE)
    if (gl_NumSamples > 1) {
        float coverage = clamp((alpha - alphaCutoff) / max(length(vec2(dFdx(alpha), dFdy(alpha))), 1e-4) + 0.5, 0.0, 1.0);
        if (coverage <= 0.0) discard;
        return coverage;
    }
#endif
    if (alpha < alphaCutoff) discard;
#endif
    return 1.0;
}
#endif
