// Fragment stage of the glTF metallic-roughness material (data/effects/pbr.effect.yaml). Texture reads sit
// behind their HAS_* switches (and the coat's behind CLEARCOAT), so a material without a map compiles without
// its fetch; each texture has its own coordinate set and transform (tessera/pbr_inputs.glsl).
#include "tessera/frame.glsl"
#include "tessera/pbr.glsl"
#include "tessera/pbr_inputs.glsl"
#include "tessera/fog.glsl"
#include "tessera/gbuffer.glsl"

uniform sampler2D metallicRoughnessTexture;
uniform sampler2D normalTexture;
uniform sampler2D occlusionTexture;
uniform sampler2D emissiveTexture;
uniform sampler2D clearcoatTexture;
uniform sampler2D clearcoatRoughnessTexture;
uniform sampler2D clearcoatNormalTexture;
uniform sampler2D specularTexture;
uniform sampler2D specularColorTexture;
uniform sampler2D transmissionTexture;
uniform sampler2D thicknessTexture;
uniform sampler2D sheenColorTexture;
uniform sampler2D sheenRoughnessTexture;
uniform sampler2D anisotropyTexture;
uniform sampler2D iridescenceTexture;
uniform sampler2D iridescenceThicknessTexture;
uniform sampler2D diffuseTransmissionTexture;
uniform sampler2D diffuseTransmissionColorTexture;
uniform sampler2D specularGlossinessTexture;

in vec3 worldPosition;
in vec3 worldNormal;
in vec3 worldTangent;
in vec3 worldBitangent;
#if TRANSMISSION
flat in float objectScale;  // the object's mean axis scale (KHR_materials_volume's thickness is in mesh units)
#endif
layout(location = 0) out vec4 fragColor;  // in the gbuffer variant: the emission (tessera/gbuffer.glsl)

// The interpolated tangent frame made orthonormal about N (Gram-Schmidt): tangent, bitangent, N.
mat3 tangentFrame(vec3 N) {
    vec3 T = normalize(worldTangent - dot(worldTangent, N) * N);
    vec3 B = normalize(worldBitangent - dot(worldBitangent, N) * N - dot(worldBitangent, T) * T);
    return mat3(T, B, N);
}

// A tangent-space normal map applied to N with that frame.
vec3 perturbedNormal(vec3 N, vec3 mapped, float scale) {
    vec3 t = mapped * 2.0 - 1.0;
    t.xy *= scale;
    return normalize(tangentFrame(N) * t);
}

void main() {
    vec4 base = tessera_pbrBaseColor();
    const float coverage = tessera_pbrMaskCoverage(base.a);
#if UNLIT
    // KHR_materials_unlit: the base colour is the output, untouched by lights, environment or emission.
#if ALPHA_MODE == ALPHA_MODE_BLEND
    fragColor = base;
#else
    fragColor = vec4(base.rgb, coverage);
#endif
#ifdef TESSERA_PASS_GBUFFER
    tessera_gbufferLitInPlace();
#endif
    return;
#endif
    float metallic = metallicFactor;
    float roughness = roughnessFactor;
#if HAS_METALLIC_ROUGHNESS_TEXTURE
    vec4 mr = texture(metallicRoughnessTexture, tessera_pbrUv(metallicRoughnessUvSet, metallicRoughnessUvTransform, metallicRoughnessUvRotation));
    roughness *= mr.g;  // glTF: G roughness, B metallic
    metallic *= mr.b;
#endif
    vec3 geometric = normalize(worldNormal);
    if (!gl_FrontFacing) geometric = -geometric;  // double-sided materials (cull: none) light their back faces too
    vec3 N = geometric;
#if HAS_NORMAL_TEXTURE
    N = perturbedNormal(geometric, texture(normalTexture, tessera_pbrUv(normalUvSet, normalUvTransform, normalUvRotation)).xyz, normalScale);
#endif
    TesseraPbrSurface s;
    s.position = worldPosition;
    s.geometricNormal = tessera_receiverNormal(worldPosition, geometric);
    s.normal = N;
    s.view = normalize(frame.cameraPosition.xyz - worldPosition);
    s.baseColor = base.rgb;
    s.metallic = clamp(metallic, 0.0, 1.0);
    s.perceptualRoughness = clamp(roughness, 0.0, 1.0);
    s.occlusion = 1.0;
#if HAS_OCCLUSION_TEXTURE
    s.occlusion = 1.0 + occlusionStrength * (texture(occlusionTexture, tessera_pbrUv(occlusionUvSet, occlusionUvTransform, occlusionUvRotation)).r - 1.0);
#endif
    s.clearcoat = 0.0;
    s.clearcoatRoughness = 0.0;
    s.clearcoatNormal = geometric;
    s.energyCompensation = ENERGY_COMPENSATION != 0 ? 1.0 : 0.0;
    s.specularF0 = vec3(0.04);
    s.specularWeight = 1.0;
    s.ior = 1.5;
    s.transmission = 0.0;
    s.thickness = 0.0;
    s.attenuationColor = vec3(1.0);
    s.attenuationDistance = 0.0;
    s.sheenColor = vec3(0.0);
    s.sheenRoughness = 0.0;
    s.anisotropy = 0.0;
    s.anisotropyDirection = vec3(1.0, 0.0, 0.0);
    s.iridescence = 0.0;
    s.iridescenceIor = 1.3;
    s.iridescenceThickness = 0.0;
    s.dispersion = 0.0;
    s.diffuseTransmission = 0.0;
    s.diffuseTransmissionColor = vec3(1.0);
#if ANISOTROPY
    {
        // KHR_materials_anisotropy: the direction (cos, sin of the rotation) turned by anisotropyTexture's RG, in the
        // tangent frame; its B scales the strength.
        vec2 direction = vec2(1.0, 0.0);
        float strength = anisotropyStrength;
#if HAS_ANISOTROPY_TEXTURE
        vec3 t = texture(anisotropyTexture, tessera_pbrUv(anisotropyUvSet, anisotropyUvTransform, anisotropyUvRotation)).xyz;
        direction = t.xy * 2.0 - 1.0;
        strength *= t.z;
#endif
        direction = mat2(cos(anisotropyRotation), sin(anisotropyRotation), -sin(anisotropyRotation), cos(anisotropyRotation)) * direction;
        s.anisotropyDirection = normalize(tangentFrame(N) * vec3(direction, 0.0));
        s.anisotropy = clamp(strength, 0.0, 1.0);
    }
#endif
#if IRIDESCENCE
    // KHR_materials_iridescence: R of iridescenceTexture scales the factor, G of iridescenceThicknessTexture picks the
    // thickness between minimum and maximum (the maximum without it).
    s.iridescence = iridescenceFactor;
#if HAS_IRIDESCENCE_TEXTURE
    s.iridescence *= texture(iridescenceTexture, tessera_pbrUv(iridescenceUvSet, iridescenceUvTransform, iridescenceUvRotation)).r;
#endif
    s.iridescenceIor = iridescenceIor;
    s.iridescenceThickness = iridescenceThicknessMaximum;
#if HAS_IRIDESCENCE_THICKNESS_TEXTURE
    s.iridescenceThickness = mix(iridescenceThicknessMinimum, iridescenceThicknessMaximum,
                                 texture(iridescenceThicknessTexture, tessera_pbrUv(iridescenceThicknessUvSet, iridescenceThicknessUvTransform, iridescenceThicknessUvRotation)).g);
#endif
#endif
#if DIFFUSE_TRANSMISSION
    // KHR_materials_diffuse_transmission: A of diffuseTransmissionTexture, RGB of diffuseTransmissionColorTexture.
    s.diffuseTransmission = diffuseTransmissionFactor;
#if HAS_DIFFUSE_TRANSMISSION_TEXTURE
    s.diffuseTransmission *= texture(diffuseTransmissionTexture, tessera_pbrUv(diffuseTransmissionUvSet, diffuseTransmissionUvTransform, diffuseTransmissionUvRotation)).a;
#endif
    s.diffuseTransmissionColor = diffuseTransmissionColorFactor;
#if HAS_DIFFUSE_TRANSMISSION_COLOR_TEXTURE
    s.diffuseTransmissionColor *= texture(diffuseTransmissionColorTexture, tessera_pbrUv(diffuseTransmissionColorUvSet, diffuseTransmissionColorUvTransform, diffuseTransmissionColorUvRotation)).rgb;
#endif
#endif
#if SHEEN
    // KHR_materials_sheen: RGB of sheenColorTexture, A of sheenRoughnessTexture.
    s.sheenColor = sheenColorFactor;
#if HAS_SHEEN_COLOR_TEXTURE
    s.sheenColor *= texture(sheenColorTexture, tessera_pbrUv(sheenColorUvSet, sheenColorUvTransform, sheenColorUvRotation)).rgb;
#endif
    s.sheenRoughness = sheenRoughnessFactor;
#if HAS_SHEEN_ROUGHNESS_TEXTURE
    s.sheenRoughness *= texture(sheenRoughnessTexture, tessera_pbrUv(sheenRoughnessUvSet, sheenRoughnessUvTransform, sheenRoughnessUvRotation)).a;
#endif
#endif
#if SPECULAR || TRANSMISSION
    s.ior = ior;
#endif
#if TRANSMISSION
    // KHR_materials_transmission (R of transmissionTexture) and KHR_materials_volume (G of thicknessTexture).
    s.transmission = transmissionFactor;
#if HAS_TRANSMISSION_TEXTURE
    s.transmission *= texture(transmissionTexture, tessera_pbrUv(transmissionUvSet, transmissionUvTransform, transmissionUvRotation)).r;
#endif
    s.thickness = thicknessFactor * objectScale;
#if HAS_THICKNESS_TEXTURE
    s.thickness *= texture(thicknessTexture, tessera_pbrUv(thicknessUvSet, thicknessUvTransform, thicknessUvRotation)).g;
#endif
    s.attenuationColor = attenuationColor;
    s.attenuationDistance = attenuationDistance * objectScale;
    s.dispersion = dispersion;
#endif
#if SPECULAR
    // KHR_materials_ior and KHR_materials_specular: the dielectric's f0 from the ior, tinted (A of specularTexture
    // scales the weight, RGB of specularColorTexture the colour).
    float reflectance = (ior - 1.0) / (ior + 1.0);
    vec3 specularColor = specularColorFactor;
    float specularWeight = specularFactor;
#if HAS_SPECULAR_TEXTURE
    specularWeight *= texture(specularTexture, tessera_pbrUv(specularUvSet, specularUvTransform, specularUvRotation)).a;
#endif
#if HAS_SPECULAR_COLOR_TEXTURE
    specularColor *= texture(specularColorTexture, tessera_pbrUv(specularColorUvSet, specularColorUvTransform, specularColorUvRotation)).rgb;
#endif
#if HAS_SPECULAR_GLOSSINESS_TEXTURE
    // KHR_materials_pbrSpecularGlossiness (converted on import): RGB the specular colour, A the glossiness.
    vec4 specularGlossiness = texture(specularGlossinessTexture, tessera_pbrUv(specularGlossinessUvSet, specularGlossinessUvTransform, specularGlossinessUvRotation));
    specularColor *= specularGlossiness.rgb;
    s.perceptualRoughness = clamp(1.0 - (1.0 - roughnessFactor) * specularGlossiness.a, 0.0, 1.0);
#endif
    s.specularF0 = min(vec3(reflectance * reflectance) * specularColor, vec3(1.0));
    s.specularWeight = specularWeight;
#endif
#if CLEARCOAT
    s.clearcoat = clearcoatFactor * texture(clearcoatTexture, tessera_pbrUv(clearcoatUvSet, clearcoatUvTransform, clearcoatUvRotation)).r;
    s.clearcoatRoughness = clamp(clearcoatRoughnessFactor *
                                     texture(clearcoatRoughnessTexture, tessera_pbrUv(clearcoatRoughnessUvSet, clearcoatRoughnessUvTransform, clearcoatRoughnessUvRotation)).g,
                                 0.0, 1.0);
#if HAS_CLEARCOAT_NORMAL_TEXTURE
    s.clearcoatNormal = perturbedNormal(
        geometric, texture(clearcoatNormalTexture, tessera_pbrUv(clearcoatNormalUvSet, clearcoatNormalUvTransform, clearcoatNormalUvRotation)).xyz,
        clearcoatNormalScale);
#endif
#endif
    vec3 emissive = emissiveFactor * emissiveStrength;
#if HAS_EMISSIVE_TEXTURE
    emissive *= texture(emissiveTexture, tessera_pbrUv(emissiveUvSet, emissiveUvTransform, emissiveUvRotation)).rgb;
#endif
#ifdef TESSERA_PASS_GBUFFER
#if !CLEARCOAT && !SPECULAR && !TRANSMISSION && !SHEEN && !ANISOTROPY && !IRIDESCENCE && !DIFFUSE_TRANSMISSION && ALPHA_MODE != ALPHA_MODE_BLEND
    // Deferred: the surface into the G-buffer, the emission here; the lighting pass adds the lights and the environment.
    tessera_writeGbuffer(s);
    fragColor = vec4(emissive, coverage);
    return;
#else
    tessera_gbufferLitInPlace();  // what the lighting pass does not evaluate: lit here, as in the forward pass
#endif
#endif
    vec3 color = tessera_pbrShade(s) + emissive;
#if ALPHA_MODE == ALPHA_MODE_BLEND
    // With the material's `state: {blend: alpha}`; fogged here, as the opaque scene behind it was by its own pass.
    vec4 fog = tessera_fog(frame.cameraPosition.xyz, worldPosition);
    fragColor = vec4(color * fog.a + fog.rgb, base.a);
#else
    fragColor = vec4(color, coverage);
#endif
}
