// The seed's material (SEED.md "Material"): Lambert diffuse; Blinn-Phong specular blended with the
// Heidrich-Seidel anisotropic model by `anisotropy`; plus a metallic parameter and a clear-coat lobe.
// tests/gl/material_reference_test.cpp holds the CPU reference of exactly these formulas.
#ifndef TESSERA_BRDF_GLSL
#define TESSERA_BRDF_GLSL

struct TesseraSurface {
    vec3 position;
    vec3 normal;        // shading normal (after the normal map)
    vec3 geometricNormal;
    vec3 tangent;       // thread direction for the anisotropic model
    vec3 view;          // unit vector to the viewer
    vec3 diffuseColor;
    vec3 specularColor;
    float specularPower;
    float smoothness;   // 0 matte .. 1 shiny: how much specular is added
    float anisotropy;   // 0 Blinn-Phong .. 1 Heidrich-Seidel
    float metallic;     // 0 dielectric .. 1 metal (diffuse goes, specular takes the diffuse colour)
    float clearcoat;    // strength of a white, sharp second lobe
    float clearcoatPower;
    float ambientOcclusion;
};

float tessera_blinnPhong(vec3 N, vec3 L, vec3 V, float power) {
    vec3 H = normalize(L + V);
    return pow(max(dot(N, H), 0.0), power);
}

float tessera_heidrichSeidel(vec3 N, vec3 D, vec3 L, vec3 V, float power) {
    vec3 T = normalize(D - dot(D, N) * N);
    vec3 P = normalize(L - dot(L, T) * T);
    vec3 R = normalize(-L + 2.0 * dot(L, P) * P);
    return pow(max(dot(V, R), 0.0), power);
}

// Light reflected towards the viewer for unit radiance arriving from L.
vec3 tessera_shade(TesseraSurface s, vec3 L) {
    float NdotL = max(dot(s.normal, L), 0.0);
    if (NdotL <= 0.0) return vec3(0.0);
    float iso = tessera_blinnPhong(s.normal, L, s.view, s.specularPower);
    float aniso = tessera_heidrichSeidel(s.normal, s.tangent, L, s.view, s.specularPower);
    float lobe = mix(iso, aniso, s.anisotropy);
    vec3 diffuse = s.diffuseColor * (1.0 - s.metallic) * NdotL * s.ambientOcclusion;
    vec3 specularColor = mix(s.specularColor, s.diffuseColor, s.metallic);
    vec3 specular = specularColor * s.smoothness * lobe;
    // Clear coat: Schlick Fresnel with F0 = 0.04 weights a white Blinn-Phong lobe and dims what lies under it.
    float fresnel = 0.04 + 0.96 * pow(clamp(1.0 - dot(s.normal, s.view), 0.0, 1.0), 5.0);
    float coat = s.clearcoat * fresnel;
    vec3 coatLobe = vec3(coat * tessera_blinnPhong(s.normal, L, s.view, s.clearcoatPower));
    return (diffuse + specular) * (1.0 - coat) + coatLobe;
}
#endif
