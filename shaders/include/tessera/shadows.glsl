// Shadow lookups for every light kind, with percentage-closer filtering. Shadow maps are bound by the engine
// (units after the material's own textures); the light block says which slot and kind each light uses.
#ifndef TESSERA_SHADOWS_GLSL
#define TESSERA_SHADOWS_GLSL
#include "tessera/lights.glsl"

// All 2D maps are layers of one array, all cube maps cubes of one cube-map array (slot = layer / cube index).
uniform sampler2DArrayShadow tessera_shadow2D;
uniform samplerCubeArrayShadow tessera_shadowCube;

float tessera_shadow2DLookup(int slot, vec3 uvz, int radius, float texel) {
    float sum = 0.0;
    int taps = 0;
    for (int y = -radius; y <= radius; ++y)
        for (int x = -radius; x <= radius; ++x) {
            sum += texture(tessera_shadow2D, vec4(uvz.xy + vec2(x, y) * texel, float(slot), uvz.z));
            ++taps;
        }
    return sum / float(taps);
}

float tessera_shadowCubeLookup(int slot, vec3 direction, float reference, int radius, float texel) {
    // PCF on the cube: offsets in the plane perpendicular to the lookup direction, one texel apart.
    vec3 axis = abs(direction.y) < 0.99 ? vec3(0, 1, 0) : vec3(1, 0, 0);
    vec3 u = normalize(cross(direction, axis));
    vec3 v = cross(direction, u);
    float scale = 2.0 * texel * length(direction);
    float sum = 0.0;
    int taps = 0;
    for (int y = -radius; y <= radius; ++y)
        for (int x = -radius; x <= radius; ++x) {
            vec3 d = direction + (u * float(x) + v * float(y)) * scale;
            sum += texture(tessera_shadowCube, vec4(d, float(slot)), reference);
            ++taps;
        }
    return sum / float(taps);
}

// 1 lit, 0 shadowed. N is the geometric normal, used for a small normal offset against acne.
float tessera_shadow(int i, vec3 P, vec3 N) {
    TesseraLight light = lights.items[i];
    if (light.spot.z < 0.0) return 1.0;
    int slot = int(light.spot.z + 0.5);
    float bias = light.shadowParams.x;
    int radius = int(light.shadowParams.y + 0.5);
    float texel = light.shadowParams.z;
    if (light.spot.w < 0.5) {
        vec4 clip = light.shadowMatrix * vec4(P + N * 0.02, 1.0);
        vec3 uvz = clip.xyz / clip.w * 0.5 + 0.5;
        if (any(lessThan(uvz, vec3(0.0))) || any(greaterThan(uvz, vec3(1.0)))) return 1.0;
        uvz.z -= bias;
        return tessera_shadow2DLookup(slot, uvz, radius, texel);
    }
    vec3 direction = P + N * 0.02 - light.positionType.xyz;
    float reference = length(direction) / light.shadowParams.w - bias;
    if (reference >= 1.0) return 1.0;
    return tessera_shadowCubeLookup(slot, direction, reference, radius, texel);
}
#endif
