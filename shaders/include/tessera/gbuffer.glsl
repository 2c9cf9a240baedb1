// The G-buffer of deferred shading (issue #17): what tessera_pbrShade needs of a surface besides its position,
// which the lighting pass rebuilds from depth. Three rgba16f targets (data/pipelines/forward.pipeline.yaml):
//   gbuffer0  base colour (linear RGB), metallic
//   gbuffer1  shading normal (world, xyz), perceptual roughness
//   gbuffer2  receiver-plane normal (tessera_receiverNormal, octahedral xy), occlusion, and where the lighting pass
//             lights the pixel 1 + the energy compensation (1 or 2; 0: nothing drawn there, or an object that lit itself)
// The `gbuffer` variant of an effect (TESSERA_PASS_GBUFFER) writes these at locations 1-3 and its emission at 0;
// what the lighting pass does not evaluate (a clear coat, KHR_materials_ior/specular, transmission, sheen, unlit, blending) it lights in place and
// marks 0 (tessera_gbufferLitInPlace).
#ifndef TESSERA_GBUFFER_GLSL
#define TESSERA_GBUFFER_GLSL
#include "tessera/pbr.glsl"

// Octahedral encoding of a unit vector (Cigolle et al. 2014), exact to the half float's precision.
vec2 tessera_octEncode(vec3 n) {
    n /= abs(n.x) + abs(n.y) + abs(n.z);
    vec2 e = n.xy;
    if (n.z < 0.0) e = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
    return e;
}
vec3 tessera_octDecode(vec2 e) {
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
    return normalize(n);
}

#if defined(TESSERA_PASS_GBUFFER) && defined(TESSERA_STAGE_FRAGMENT)
layout(location = 1) out vec4 tessera_gbuffer0;
layout(location = 2) out vec4 tessera_gbuffer1;
layout(location = 3) out vec4 tessera_gbuffer2;
void tessera_writeGbuffer(TesseraPbrSurface s) {
    tessera_gbuffer0 = vec4(s.baseColor, s.metallic);
    tessera_gbuffer1 = vec4(s.normal, s.perceptualRoughness);
    tessera_gbuffer2 = vec4(tessera_octEncode(s.geometricNormal), s.occlusion, 1.0 + s.energyCompensation);
}
void tessera_gbufferLitInPlace() {
    tessera_gbuffer0 = vec4(0.0);
    tessera_gbuffer1 = vec4(0.0);
    tessera_gbuffer2 = vec4(0.0);
}
#endif

// The surface at a pixel the lighting pass lights (gbuffer2.w >= 1); position and view are the caller's.
TesseraPbrSurface tessera_readGbuffer(vec4 g0, vec4 g1, vec4 g2) {
    TesseraPbrSurface s;
    s.baseColor = g0.rgb;
    s.metallic = g0.a;
    s.normal = normalize(g1.xyz);
    s.perceptualRoughness = g1.w;
    s.geometricNormal = tessera_octDecode(g2.xy);
    s.occlusion = g2.z;
    s.clearcoat = 0.0;
    s.clearcoatRoughness = 0.0;
    s.clearcoatNormal = s.normal;
    s.specularF0 = vec3(0.04);
    s.specularWeight = 1.0;
    s.ior = 1.5;
    s.transmission = 0.0;
    s.thickness = 0.0;
    s.attenuationColor = vec3(1.0);
    s.attenuationDistance = 0.0;
    s.sheenColor = vec3(0.0);
    s.sheenRoughness = 0.0;
    s.energyCompensation = g2.w > 1.5 ? 1.0 : 0.0;
    return s;
}
#endif
