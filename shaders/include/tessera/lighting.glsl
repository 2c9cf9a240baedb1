// Sums every light of the scene over a surface, with shadows. Used by every lit effect.
#ifndef TESSERA_LIGHTING_GLSL
#define TESSERA_LIGHTING_GLSL
#include "tessera/brdf.glsl"
#include "tessera/environment.glsl"
#include "tessera/shadows.glsl"

// The flat ambient colour, plus the environment's diffuse light (irradiance / pi: the radiance a white
// Lambertian surface sends back).
vec3 tessera_ambientLight(vec3 N) {
    vec3 ambient = lights.ambient.rgb;
    if (tessera_hasEnvironment()) ambient += tessera_environmentIrradiance(N) * 0.318309886;
    return ambient;
}

vec3 tessera_ambient(TesseraSurface s) {
    return tessera_ambientLight(s.normal) * s.diffuseColor * (1.0 - 0.5 * s.metallic) * s.ambientOcclusion;
}

vec3 tessera_lightSurface(TesseraSurface s) {
    vec3 color = tessera_ambient(s);
    TesseraLightLoop loop = tessera_lightsAt(s.position);
    for (int k = 0; k < loop.count; ++k) {
        int i = tessera_lightIndex(loop, k);
        vec3 L;
        vec3 radiance = tessera_lightIncoming(i, s.position, L);
        if (dot(radiance, radiance) <= 0.0) continue;
        float visibility = tessera_shadow(i, s.position, s.geometricNormal);
        color += radiance * visibility * tessera_shade(s, L);
    }
    return color;
}

// Diffuse only (terrain: the seed's terrain receives shadows and diffuse light, no specular).
vec3 tessera_lightDiffuse(vec3 P, vec3 N, vec3 albedo) {
    vec3 color = tessera_ambientLight(N) * albedo;
    vec3 receiver = tessera_receiverNormal(P, N);
    TesseraLightLoop loop = tessera_lightsAt(P);
    for (int k = 0; k < loop.count; ++k) {
        int i = tessera_lightIndex(loop, k);
        vec3 L;
        vec3 radiance = tessera_lightIncoming(i, P, L);
        if (dot(radiance, radiance) <= 0.0) continue;
        color += radiance * tessera_shadow(i, P, receiver) * albedo * max(dot(N, L), 0.0);
    }
    return color;
}
#endif
