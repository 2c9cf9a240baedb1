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
#endif
