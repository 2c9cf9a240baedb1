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
// KHR_materials_transmission replaces that share of the dielectric's diffuse light by light from behind the surface:
// the opaque scene (tessera_sceneColor, a copy pass's mip chain, blurred by roughness widened by the ior as the Khronos
// viewer does) seen through the refracted ray; with KHR_materials_volume the ray crosses `thickness` (measured along
// the normal, so a slab is exact) and is attenuated by Beer-Lambert, attenuationColor after attenuationDistance.
// Lights behind the surface shine through it on a GGX lobe about their direction mirrored through the surface.
// KHR_materials_sheen lays a "Charlie" lobe (tessera/sheen.glsl) over the base, which keeps what the sheen's albedo
// (the DFG table's z) leaves: 1 - max(sheen colour) E(N.V), and for a light the smaller of that at N.V and at N.L.
// KHR_materials_anisotropy stretches the GGX lobe along a direction of the tangent plane (alpha along it mixed towards 1 by
// the strength squared, across it the roughness's): the anisotropic GGX distribution and its height-correlated Smith
// visibility for lights, and for the environment the normal bent towards the direction across, as the Khronos viewer does.
// KHR_materials_iridescence replaces the Fresnel of both the dielectric and the metal, by its factor, with a thin film's
// (tessera/iridescence.glsl) at N.V; the dielectric's diffuse keeps what the film does not reflect.
// KHR_materials_dispersion refracts red, green and blue at their own ior (transmission through a volume).
// KHR_materials_diffuse_transmission lets a share of the diffuse light through the surface: lights behind it shine on a
// Lambert lobe of diffuseTransmissionColor about -N (their shadow looked up on that side), the environment from -N.
// tests/gl/pbr_test.cpp checks it against a CPU evaluation and a white furnace.
#ifndef TESSERA_PBR_GLSL
#define TESSERA_PBR_GLSL
#include "tessera/environment.glsl"
#include "tessera/shadows.glsl"
#include "tessera/sheen.glsl"
#include "tessera/iridescence.glsl"

#ifndef ENERGY_COMPENSATION
#define ENERGY_COMPENSATION 1
#endif
#ifndef CLEARCOAT
#define CLEARCOAT 0
#endif
#ifndef SPECULAR
#define SPECULAR 0
#endif
#ifndef TRANSMISSION
#define TRANSMISSION 0
#endif
#ifndef SHEEN
#define SHEEN 0
#endif
#ifndef ANISOTROPY
#define ANISOTROPY 0
#endif
#ifndef IRIDESCENCE
#define IRIDESCENCE 0
#endif
#ifndef DIFFUSE_TRANSMISSION
#define DIFFUSE_TRANSMISSION 0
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
    float ior;             // index of refraction (transmission's refraction and blur)
    float transmission;    // KHR_materials_transmission: share of the diffuse light that comes through the surface
    float thickness;       // KHR_materials_volume: world-space thickness under the surface (0: thin-walled)
    vec3 attenuationColor; // what white light becomes after attenuationDistance in the volume
    float attenuationDistance;  // 0: no attenuation (glTF's infinity)
    vec3 sheenColor;       // KHR_materials_sheen: black for none
    float sheenRoughness;
    float anisotropy;         // KHR_materials_anisotropy's strength, 0: none
    vec3 anisotropyDirection; // unit, in the tangent plane: the direction the highlight stretches along
    float iridescence;        // KHR_materials_iridescence's factor, 0: none
    float iridescenceIor;
    float iridescenceThickness;  // nanometres
    float dispersion;         // KHR_materials_dispersion: 20 / Abbe number (0: none)
    float diffuseTransmission;   // KHR_materials_diffuse_transmission's factor, 0: none
    vec3 diffuseTransmissionColor;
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

// Anisotropic GGX (Heitz 2014): alpha `at` along the direction T, `ab` along B = N x T; the visibility is the
// height-correlated Smith term divided by 4 N.L N.V, as tessera_visibilitySmithGgx.
float tessera_distributionGgxAnisotropic(float NoH, float ToH, float BoH, float at, float ab) {
    float a2 = at * ab;
    vec3 f = vec3(ab * ToH, at * BoH, a2 * NoH);
    float w2 = a2 / max(dot(f, f), 1e-12);
    return a2 * w2 * w2 / TESSERA_PI;
}
float tessera_visibilitySmithGgxAnisotropic(float NoV, float NoL, float ToV, float BoV, float ToL, float BoL, float at, float ab) {
    float lambdaV = NoL * length(vec3(at * ToV, ab * BoV, NoV));
    float lambdaL = NoV * length(vec3(at * ToL, ab * BoL, NoL));
    return 0.5 / max(lambdaV + lambdaL, 1e-9);
}

vec3 tessera_fresnelSchlick(float VoH, vec3 f0, float f90) {
    float f = pow(clamp(1.0 - VoH, 0.0, 1.0), 5.0);  // a rounded dot of 1.0000001 must not reach pow(negative)
    return f0 + (f90 - f0) * f;
}
vec3 tessera_fresnelSchlick(float VoH, vec3 f0) { return tessera_fresnelSchlick(VoH, f0, 1.0); }

vec2 tessera_dfg(float NoV, float perceptualRoughness) { return texture(tessera_dfgLut, vec2(NoV, perceptualRoughness)).xy; }
float tessera_sheenAlbedo(float NoV, float sheenRoughness) { return texture(tessera_dfgLut, vec2(NoV, sheenRoughness)).z; }

// `on`: the surface's energyCompensation (a constant in a forward pass, from the G-buffer in deferred lighting).
vec3 tessera_energyCompensation(vec2 dfg, vec3 f0, float on) {
    return 1.0 + on * f0 * (1.0 / max(dfg.x + dfg.y, 1e-4) - 1.0);
}

#if TRANSMISSION
uniform sampler2D tessera_sceneColor;  // the opaque scene this frame, with mips (engine/render engine_textures.hpp)

// Beer-Lambert over `distance` in the volume: attenuationColor^(distance / attenuationDistance).
vec3 tessera_volumeAttenuation(float distance, vec3 color, float attenuationDistance) {
    if (attenuationDistance <= 0.0 || distance <= 0.0) return vec3(1.0);
    return pow(max(color, vec3(1e-6)), vec3(distance / attenuationDistance));
}

// The ray through the volume: refracted at the surface, `thickness` deep along the normal.
vec3 tessera_transmissionRay(TesseraPbrSurface s, vec3 N, vec3 V, float ior) {
    if (s.thickness <= 0.0) return vec3(0.0);
    vec3 r = refract(-V, N, 1.0 / max(ior, 1.0));
    return r * (s.thickness / max(dot(-N, r), 0.2));
}

// The opaque scene where a ray through the volume at `ior` leaves it, blurred by the roughness (widened by the ior), and
// the ray's length.
vec3 tessera_sceneBehind(TesseraPbrSurface s, vec3 N, vec3 V, float ior, out float path) {
    vec3 ray = tessera_transmissionRay(s, N, V, ior);
    path = length(ray);
    vec4 clip = frame.viewProjection * vec4(s.position + ray, 1.0);  // as the opaque scene was drawn (jittered too)
    vec2 at = clip.xy / max(clip.w, 1e-6) * 0.5 + 0.5;
    // The blur as a share of the view whatever its size (the Khronos viewer's: level 10 r of a 1024-pixel mip chain).
    float rough = s.perceptualRoughness * clamp(ior * 2.0 - 2.0, 0.0, 1.0);
    float lod = max(log2(max(frame.cameraViewport.x, 1.0)) - 10.0 + 10.0 * rough, 0.0);
    return textureLod(tessera_sceneColor, at, lod).rgb;
}

// Light from behind the surface, before the surface's colour and Fresnel, attenuated on its way through. With
// dispersion each channel goes its own way: ior -/+ (ior - 1) 0.025 dispersion for red and blue (KHR_materials_dispersion).
vec3 tessera_transmittedLight(TesseraPbrSurface s, vec3 N, vec3 V) {
    float path;
    vec3 behind = tessera_sceneBehind(s, N, V, s.ior, path);
    vec3 attenuation = tessera_volumeAttenuation(path, s.attenuationColor, s.attenuationDistance);
    if (s.dispersion > 0.0 && s.thickness > 0.0) {
        float spread = (s.ior - 1.0) * 0.025 * s.dispersion;
        float pathRed, pathBlue;
        behind.r = tessera_sceneBehind(s, N, V, s.ior - spread, pathRed).r;
        behind.b = tessera_sceneBehind(s, N, V, s.ior + spread, pathBlue).b;
        attenuation.r = tessera_volumeAttenuation(pathRed, s.attenuationColor, s.attenuationDistance).r;
        attenuation.b = tessera_volumeAttenuation(pathBlue, s.attenuationColor, s.attenuationDistance).b;
    }
    return behind * attenuation;
}
#endif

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
#if ANISOTROPY
    vec3 T = s.anisotropyDirection, B = cross(N, T);
    float ToV = dot(T, V), BoV = dot(B, V);
    float alongA = mix(a, 1.0, s.anisotropy * s.anisotropy), acrossA = max(a, 1e-3);
#endif
#if IRIDESCENCE
    // The film's Fresnel at N.V over the dielectric and over the metal (the Khronos viewer evaluates it once, at N.V).
    vec3 filmDielectric = s.specularWeight * tessera_iridescence(s.iridescenceIor, s.iridescenceThickness, NoV, s.specularF0);
    vec3 filmMetal = tessera_iridescence(s.iridescenceIor, s.iridescenceThickness, NoV, s.baseColor);
#endif
    vec3 color = vec3(0.0);
    TesseraLightLoop loop = tessera_lightsAt(s.position);
    for (int k = 0; k < loop.count; ++k) {
        int i = tessera_lightIndex(loop, k);
        vec3 L;
        vec3 radiance = tessera_lightIncoming(i, s.position, L);
        float NoL = dot(N, L);
        if (dot(radiance, radiance) <= 0.0) continue;
        vec3 through = vec3(0.0);
#if TRANSMISSION
        // A light on either side shines through on a GGX lobe about its direction mirrored through the surface.
        vec3 mirrored = L - 2.0 * N * dot(N, L);
        float NoM = dot(N, mirrored);
        if (s.transmission > 0.0 && NoM > 0.0) {
            float at = a * clamp(s.ior * 2.0 - 2.0, 0.0, 1.0);
            at = max(at, TESSERA_MIN_ROUGHNESS * TESSERA_MIN_ROUGHNESS);
            vec3 Ht = normalize(V + mirrored);
            vec3 Ft = s.specularWeight * tessera_fresnelSchlick(max(dot(V, Ht), 0.0), s.specularF0);
            through = diffuseColor * s.transmission * (1.0 - Ft) * tessera_distributionGgx(max(dot(N, Ht), 0.0), at) *
                      tessera_visibilitySmithGgx(NoV, NoM, at) * NoM;
        }
#endif
#if DIFFUSE_TRANSMISSION
        // A light behind a thin surface: a Lambert lobe about -N of the transmission colour, weighted by what the
        // dielectric's Fresnel at the view lets out (the light leaves towards the camera through the front face).
        if (NoL < 0.0 && s.diffuseTransmission > 0.0)
            through += s.diffuseTransmissionColor * (s.diffuseTransmission * (1.0 - s.metallic) * (1.0 - s.transmission) / TESSERA_PI * -NoL) *
                       (1.0 - s.specularWeight * tessera_fresnelSchlick(NoV, s.specularF0));
#endif
        if (NoL <= 0.0 && dot(through, through) <= 0.0) continue;
        // A light behind the surface (only what comes through shows) is shadowed on that side: the surface itself must
        // not shadow it.
        vec3 receiver = NoL <= 0.0 ? -s.geometricNormal : s.geometricNormal;
        NoL = max(NoL, 0.0);
        vec3 H = normalize(V + L);
        float NoH = max(dot(N, H), 0.0), VoH = max(dot(V, H), 0.0);
#if IRIDESCENCE
        vec3 dielectricF = mix(s.specularWeight * tessera_fresnelSchlick(VoH, s.specularF0), filmDielectric, s.iridescence);
        vec3 F = mix(dielectricF, mix(tessera_fresnelSchlick(VoH, s.baseColor), filmMetal, s.iridescence), s.metallic);
#else
        vec3 F = tessera_fresnelSchlick(VoH, f0, f90);
        vec3 dielectricF = s.specularWeight * tessera_fresnelSchlick(VoH, s.specularF0);
#endif
#if ANISOTROPY
        float lobe = tessera_distributionGgxAnisotropic(NoH, dot(T, H), dot(B, H), alongA, acrossA) *
                     tessera_visibilitySmithGgxAnisotropic(NoV, NoL, ToV, BoV, dot(T, L), dot(B, L), alongA, acrossA);
#else
        float lobe = tessera_distributionGgx(NoH, a) * tessera_visibilitySmithGgx(NoV, NoL, a);
#endif
        vec3 specular = lobe * F * compensation;
        vec3 diffuse = diffuseColor / TESSERA_PI * (1.0 - dielectricF) * (1.0 - s.transmission);
#if DIFFUSE_TRANSMISSION
        diffuse *= 1.0 - s.diffuseTransmission;
#endif
        vec3 reflected = (diffuse + specular) * NoL + through;
#if SHEEN
        {
            float sheenR = max(s.sheenRoughness, TESSERA_MIN_SHEEN_ROUGHNESS);
            float peak = max(s.sheenColor.r, max(s.sheenColor.g, s.sheenColor.b));
            float scaling = min(1.0 - peak * tessera_sheenAlbedo(NoV, sheenR), 1.0 - peak * tessera_sheenAlbedo(max(NoL, 1e-4), sheenR));
            reflected = reflected * scaling +
                        s.sheenColor * tessera_sheenDistribution(NoH, sheenR) * tessera_sheenVisibility(NoV, max(NoL, 1e-4), sheenR) * NoL;
        }
#endif
#if CLEARCOAT
        // The coat: its lobe on its own normal, and what its Fresnel reflects taken from the base.
        float coatNoL = max(dot(s.clearcoatNormal, L), 0.0), coatNoH = max(dot(s.clearcoatNormal, H), 0.0);
        float coatA = max(s.clearcoatRoughness, TESSERA_MIN_ROUGHNESS);
        coatA *= coatA;
        float coatF = tessera_fresnelSchlick(VoH, vec3(0.04)).x * s.clearcoat;
        reflected = reflected * (1.0 - coatF) + tessera_distributionGgx(coatNoH, coatA) * tessera_visibilityKelemen(VoH) * coatF * coatNoL;
#endif
        color += reflected * radiance * tessera_shadow(i, s.position, receiver);
    }
    // Split sum: the lobe's directional albedo (f0 A + B) times the prefiltered radiance; the dielectric's diffuse
    // keeps what its specular does not reflect (compensated as its lobe is, so a white dielectric in a white furnace
    // reflects exactly what arrives), and so does the light transmission brings through it.
    vec3 specularAlbedo = (f0 * dfg.x + f90 * dfg.y) * compensation;
    vec3 dielectricF0 = s.specularF0 * s.specularWeight;
    vec3 dielectricAlbedo = (dielectricF0 * dfg.x + s.specularWeight * dfg.y) * tessera_energyCompensation(dfg, dielectricF0, s.energyCompensation);
#if IRIDESCENCE
    // The film's reflectance stands for the lobe's albedo (as the Khronos viewer's), by the iridescence factor.
    vec3 metalAlbedo = (s.baseColor * dfg.x + dfg.y) * tessera_energyCompensation(dfg, s.baseColor, s.energyCompensation);
    dielectricAlbedo = mix(dielectricAlbedo, filmDielectric, s.iridescence);
    specularAlbedo = mix(dielectricAlbedo, mix(metalAlbedo, filmMetal, s.iridescence), s.metallic);
#endif
    vec3 indirect = vec3(0.0);
    bool environment = tessera_hasEnvironment();
    if (environment) {
#if ANISOTROPY
        // The normal bent towards the one across the direction, seen from V (the Khronos viewer's approximation).
        vec3 acrossV = cross(B, V);
        vec3 bent = normalize(mix(cross(acrossV, B), N, pow(1.0 - s.anisotropy * (1.0 - roughness), 4.0)));
        vec3 R = reflect(-V, bent);
#else
        vec3 R = reflect(-V, N);
#endif
        indirect = specularAlbedo * tessera_environmentRadiance(R, roughness);
        vec3 diffuseLight = diffuseColor * tessera_environmentIrradiance(N);
#if DIFFUSE_TRANSMISSION
        diffuseLight = mix(diffuseLight, s.diffuseTransmissionColor * (1.0 - s.metallic) * tessera_environmentIrradiance(-N), s.diffuseTransmission);
#endif
        indirect += (1.0 - dielectricAlbedo) * (1.0 - s.transmission) * diffuseLight / TESSERA_PI;
    }
#if TRANSMISSION
    indirect += diffuseColor * (1.0 - dielectricAlbedo) * s.transmission * tessera_transmittedLight(s, N, V);
#endif
#if SHEEN
    {
        // The sheen lobe lit by the environment prefiltered with the Charlie lobe at its roughness, looked up along the
        // reflected ray (as the Khronos viewer does), scaled by its albedo.
        float sheenR = max(s.sheenRoughness, TESSERA_MIN_SHEEN_ROUGHNESS);
        float E = tessera_sheenAlbedo(NoV, sheenR);
        float peak = max(s.sheenColor.r, max(s.sheenColor.g, s.sheenColor.b));
        indirect *= 1.0 - peak * E;
        if (environment) indirect += s.sheenColor * E * tessera_environmentSheenRadiance(reflect(-V, N), sheenR);
    }
#endif
#if CLEARCOAT
    float coatNoV = max(dot(s.clearcoatNormal, V), 1e-4);
    float coatF = tessera_fresnelSchlick(coatNoV, vec3(0.04)).x * s.clearcoat;
    float coatRoughness = max(s.clearcoatRoughness, TESSERA_MIN_ROUGHNESS);
    indirect = indirect * (1.0 - coatF) + (environment ? tessera_environmentRadiance(reflect(-V, s.clearcoatNormal), coatRoughness) * coatF : vec3(0.0));
#endif
    color += indirect * s.occlusion;
    return color;
}
#endif
