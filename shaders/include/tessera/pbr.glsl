// The glTF 2.0 metallic-roughness BRDF (glTF spec, appendix B) with Filament's choices where the spec leaves
// room: GGX distribution, height-correlated Smith visibility, Schlick Fresnel (f90 = 1), Lambert diffuse, and
// the glTF Fresnel mix (the dielectric's diffuse is weighted by 1 - F of its 4% specular). Multiple scattering
// is compensated (Fdez-Aguera 2019, as Filament does) with the split-sum table tessera_dfgLut: for a white
// lobe (F = 1) single scattering reflects A + B, so the lobe is scaled by 1 + f0 (1 / (A + B) - 1).
// KHR_materials_clearcoat adds a dielectric layer (f0 0.04, GGX with Kelemen's visibility, its own roughness
// and normal) over the base, which keeps what the coat's Fresnel lets through (glTF's clearcoat mix).
// KHR_materials_ior and KHR_materials_specular set the dielectric's Fresnel: f0 = ((ior - 1) / (ior + 1))^2 times
// the specular colour (at most 1), both ends scaled by the specular weight (f90 = the weight); the diffuse keeps
// what that Fresnel does not reflect. Their defaults (ior 1.5, weight 1, white) are the core material's 0.04 and 1.
// tests/gl/pbr_test.cpp checks it against a CPU evaluation and a white furnace.
#ifndef TESSERA_PBR_GLSL
#define TESSERA_PBR_GLSL
#include "tessera/environment.glsl"
#include "tessera/shadows.glsl"

#ifndef ENERGY_COMPENSATION
#define ENERGY_COMPENSATION 1
#endif
#ifndef CLEARCOAT
#define CLEARCOAT 0
#endif
#ifndef SPECULAR
#define SPECULAR 0
#endif

uniform sampler2D tessera_dfgLut;  // x = A, y = B of the split sum; u = N.V, v = perceptual roughness

const float TESSERA_PI = 3.14159265358979;
const float TESSERA_MIN_ROUGHNESS = 0.045;  // keeps a punctual light's highlight finite (Filament's limit)

struct TesseraPbrSurface {
    vec3 position;
    vec3 normal;           // shading normal (normal map applied)
    vec3 geometricNormal;  // the triangle's (shadow receiver plane)
    vec3 view;             // towards the camera
    vec3 baseColor;
    float metallic;
    float perceptualRoughness;
    float occlusion;       // ambient occlusion: scales environment light only (glTF)
    float clearcoat;       // the coat's strength, 0: none
    float clearcoatRoughness;
    vec3 clearcoatNormal;
    vec3 specularF0;       // the dielectric's reflectance at normal incidence (0.04 for glTF's default ior 1.5)
    float specularWeight;  // KHR_materials_specular's factor: scales the dielectric's Fresnel (its f90)
    float energyCompensation;  // 1: the multiple-scattering compensation (the ENERGY_COMPENSATION axis), 0: none
};

float tessera_distributionGgx(float NoH, float a) {
    float a2 = a * a;
    float f = (NoH * a2 - NoH) * NoH + 1.0;
    return a2 / (TESSERA_PI * f * f);
}

// Height-correlated Smith, already divided by 4 N.L N.V.
float tessera_visibilitySmithGgx(float NoV, float NoL, float a) {
    float a2 = a * a;
    float lambdaV = NoL * sqrt((NoV - NoV * a2) * NoV + a2);
    float lambdaL = NoV * sqrt((NoL - NoL * a2) * NoL + a2);
    return 0.5 / max(lambdaV + lambdaL, 1e-9);
}

// Kelemen and Szirmay-Kalos's visibility for the coat (cheap, and a coat is smooth).
float tessera_visibilityKelemen(float LoH) { return 0.25 / max(LoH * LoH, 1e-4); }

vec3 tessera_fresnelSchlick(float VoH, vec3 f0, float f90) {
    float f = pow(clamp(1.0 - VoH, 0.0, 1.0), 5.0);  // a rounded dot of 1.0000001 must not reach pow(negative)
    return f0 + (f90 - f0) * f;
}
vec3 tessera_fresnelSchlick(float VoH, vec3 f0) { return tessera_fresnelSchlick(VoH, f0, 1.0); }

vec2 tessera_dfg(float NoV, float perceptualRoughness) { return texture(tessera_dfgLut, vec2(NoV, perceptualRoughness)).xy; }

// `on`: the surface's energyCompensation (a constant in a forward pass, from the G-buffer in deferred lighting).
vec3 tessera_energyCompensation(vec2 dfg, vec3 f0, float on) {
    return 1.0 + on * f0 * (1.0 / max(dfg.x + dfg.y, 1e-4) - 1.0);
}

// Outgoing radiance towards the camera: every light (with shadows), then the environment.
vec3 tessera_pbrShade(TesseraPbrSurface s) {
    vec3 N = s.normal, V = s.view;
    float NoV = max(dot(N, V), 1e-4);
    float roughness = max(s.perceptualRoughness, TESSERA_MIN_ROUGHNESS);
    float a = roughness * roughness;
    // The dielectric's Fresnel (weighted) and the metal's (the base colour, f90 1), mixed by metalness.
    vec3 f0 = mix(s.specularF0 * s.specularWeight, s.baseColor, s.metallic);
    float f90 = mix(s.specularWeight, 1.0, s.metallic);
    vec3 diffuseColor = s.baseColor * (1.0 - s.metallic);
    vec2 dfg = tessera_dfg(NoV, roughness);
    vec3 compensation = tessera_energyCompensation(dfg, f0, s.energyCompensation);
    vec3 color = vec3(0.0);
    TesseraLightLoop loop = tessera_lightsAt(s.position);
    for (int k = 0; k < loop.count; ++k) {
        int i = tessera_lightIndex(loop, k);
        vec3 L;
        vec3 radiance = tessera_lightIncoming(i, s.position, L);
        float NoL = dot(N, L);
        if (NoL <= 0.0 || dot(radiance, radiance) <= 0.0) continue;
        vec3 H = normalize(V + L);
        float NoH = max(dot(N, H), 0.0), VoH = max(dot(V, H), 0.0);
        vec3 F = tessera_fresnelSchlick(VoH, f0, f90);
        vec3 specular = tessera_distributionGgx(NoH, a) * tessera_visibilitySmithGgx(NoV, NoL, a) * F * compensation;
        vec3 diffuse = diffuseColor / TESSERA_PI * (1.0 - s.specularWeight * tessera_fresnelSchlick(VoH, s.specularF0));
        vec3 reflected = (diffuse + specular) * NoL;
#if CLEARCOAT
        // The coat: its lobe on its own normal, and what its Fresnel reflects taken from the base.
        float coatNoL = max(dot(s.clearcoatNormal, L), 0.0), coatNoH = max(dot(s.clearcoatNormal, H), 0.0);
        float coatA = max(s.clearcoatRoughness, TESSERA_MIN_ROUGHNESS);
        coatA *= coatA;
        float coatF = tessera_fresnelSchlick(VoH, vec3(0.04)).x * s.clearcoat;
        reflected = reflected * (1.0 - coatF) + tessera_distributionGgx(coatNoH, coatA) * tessera_visibilityKelemen(VoH) * coatF * coatNoL;
#endif
        color += reflected * radiance * tessera_shadow(i, s.position, s.geometricNormal);
    }
    if (tessera_hasEnvironment()) {
        // Split sum: the lobe's directional albedo (f0 A + B) times the prefiltered radiance; the dielectric's
        // diffuse keeps what its specular does not reflect.
        vec3 specularAlbedo = (f0 * dfg.x + f90 * dfg.y) * compensation;
        // (compensated as its lobe is, so a white dielectric in a white furnace reflects exactly what arrives)
        vec3 dielectricF0 = s.specularF0 * s.specularWeight;
        vec3 dielectricAlbedo = (dielectricF0 * dfg.x + s.specularWeight * dfg.y) * tessera_energyCompensation(dfg, dielectricF0, s.energyCompensation);
        vec3 R = reflect(-V, N);
        vec3 indirect = specularAlbedo * tessera_environmentRadiance(R, roughness);
        indirect += diffuseColor * (1.0 - dielectricAlbedo) * tessera_environmentIrradiance(N) / TESSERA_PI;
#if CLEARCOAT
        float coatNoV = max(dot(s.clearcoatNormal, V), 1e-4);
        float coatF = tessera_fresnelSchlick(coatNoV, vec3(0.04)).x * s.clearcoat;
        float coatRoughness = max(s.clearcoatRoughness, TESSERA_MIN_ROUGHNESS);
        indirect = indirect * (1.0 - coatF) + tessera_environmentRadiance(reflect(-V, s.clearcoatNormal), coatRoughness) * coatF;
#endif
        color += indirect * s.occlusion;
    }
    return color;
}
#endif
