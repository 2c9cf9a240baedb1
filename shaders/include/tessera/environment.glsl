// Light from every direction (the scene's `environment:`), for every lit effect. Diffuse: irradiance as
// spherical harmonics of bands 0-2, already convolved with the cosine lobe by the engine (render/environment.cpp),
// so E(n) is a dot product. Specular: the radiance arriving along the reflected ray, from the GGX-prefiltered
// cube map (one level per perceptual roughness 0, .25, .5, .75, 1; trilinear between them).
#ifndef TESSERA_ENVIRONMENT_GLSL
#define TESSERA_ENVIRONMENT_GLSL
#include "tessera/lights.glsl"

uniform samplerCube tessera_environmentMap;
uniform samplerCube tessera_environmentSheen;  // the same light prefiltered with KHR_materials_sheen's Charlie lobe

bool tessera_hasEnvironment() { return lights.environment.w > 0.5; }

// Irradiance (W/m^2 per unit of radiance) arriving at a surface with normal n.
vec3 tessera_environmentIrradiance(vec3 n) {
    vec3 e = lights.environmentSH[0].rgb * 0.282095;
    e += lights.environmentSH[1].rgb * (0.488603 * n.y);
    e += lights.environmentSH[2].rgb * (0.488603 * n.z);
    e += lights.environmentSH[3].rgb * (0.488603 * n.x);
    e += lights.environmentSH[4].rgb * (1.092548 * n.x * n.y);
    e += lights.environmentSH[5].rgb * (1.092548 * n.y * n.z);
    e += lights.environmentSH[6].rgb * (0.315392 * (3.0 * n.z * n.z - 1.0));
    e += lights.environmentSH[7].rgb * (1.092548 * n.x * n.z);
    e += lights.environmentSH[8].rgb * (0.546274 * (n.x * n.x - n.y * n.y));
    return max(e, vec3(0.0));
}

// Radiance along R, prefiltered for a GGX lobe of the given perceptual roughness.
vec3 tessera_environmentRadiance(vec3 R, float perceptualRoughness) {
    return textureLod(tessera_environmentMap, R, perceptualRoughness * lights.environment.x).rgb;
}
// Radiance along R, prefiltered for a Charlie sheen lobe of the given roughness (render/environment.cpp).
vec3 tessera_environmentSheenRadiance(vec3 R, float sheenRoughness) {
    return textureLod(tessera_environmentSheen, R, sheenRoughness * lights.environment.x).rgb;
}
#endif
