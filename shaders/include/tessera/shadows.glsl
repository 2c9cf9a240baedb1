// Shadow lookups for every light kind, with percentage-closer filtering. Shadow maps are bound by the engine
// (units after the material's own textures); the light block says which slot and kind each light uses.
//
// One bias model for all kinds (README "Shadows"), in units that do not change with distance:
// - the receiver point moves `normal bias` shadow texels along its geometric normal (the texel's world size
//   at the receiver) and `depth bias` metres towards the light;
// - every PCF tap compares with the depth of the receiver's plane under that tap, not with the centre's
//   depth, so a surface at an angle to the light does not shadow itself when filtered;
// - the caster side adds a slope-scaled offset while the map is drawn (polygon offset for 2D maps, the same
//   formula in shaders/engine/shadow_cube.frag for cube maps).
#ifndef TESSERA_SHADOWS_GLSL
#define TESSERA_SHADOWS_GLSL
#include "tessera/frame.glsl"
#include "tessera/lights.glsl"

// All 2D maps (spots, directional lights and their cascades) are layers of one array, all cube maps cubes of
// one cube-map array (slot = layer / cube index).
uniform sampler2DArrayShadow tessera_shadow2D;
uniform samplerCubeArrayShadow tessera_shadowCube;

// The plane of the triangle being shaded (from screen-space derivatives), facing like N: the receiver plane
// that PCF taps compare with. Call it from uniform control flow (before any light loop). Fragment stages only:
// deferred lighting reads the one its G-buffer pass stored (tessera/gbuffer.glsl).
#ifdef TESSERA_STAGE_FRAGMENT
vec3 tessera_receiverNormal(vec3 worldPosition, vec3 N) {
    vec3 face = cross(dFdx(worldPosition), dFdy(worldPosition));
    float len = length(face);
    if (!(len > 1e-12)) return N;
    face /= len;
    return dot(face, N) < 0.0 ? -face : face;
}
#endif

vec3 tessera_shadowProject(mat4 m, vec3 world) {
    vec4 clip = m * vec4(world, 1.0);
    return clip.xyz / clip.w * 0.5 + 0.5;
}

// Two unit vectors spanning the plane perpendicular to n.
void tessera_shadowBasis(vec3 n, out vec3 u, out vec3 v) {
    u = normalize(cross(n, abs(n.y) < 0.99 ? vec3(0, 1, 0) : vec3(1, 0, 0)));
    v = cross(n, u);
}

// A 2D map (layer `layer` of the array) seen through `m`, for the receiver point Q (already biased) on a plane
// with normal N, lit from direction L. `step` is a world length about one texel long on the receiver.
float tessera_shadow2DLookup(mat4 m, float layer, vec3 Q, vec3 N, vec3 L, float step, int radius, float texel) {
    vec3 uvz = tessera_shadowProject(m, Q);
    if (any(lessThan(uvz, vec3(0.0))) || any(greaterThan(uvz, vec3(1.0)))) return 1.0;
    // The receiver plane's depth is affine in the map's (u, v) (a projective map keeps planes planar):
    // solve for its gradient from two points of the plane.
    vec3 t1, t2;
    tessera_shadowBasis(N, t1, t2);
    vec3 a = tessera_shadowProject(m, Q + t1 * step) - uvz;
    vec3 b = tessera_shadowProject(m, Q + t2 * step) - uvz;
    float det = a.x * b.y - a.y * b.x;
    vec2 gradient = abs(det) > 1e-14 ? vec2(a.z * b.y - a.y * b.z, a.x * b.z - b.x * a.z) / det : vec2(0.0);
    // The filtered compare reads the texels around each tap, up to one texel away: allow the plane's depth
    // change over one texel in each direction (the receiver-side slope bias, exact for a plane).
    // Not capped: near a curved receiver's terminator (a low-poly sphere) a cap of 8 texels' depth brought
    // back acne; where the light grazes a receiver its contribution (N.L) is near zero anyway.
    float slack = (abs(gradient.x) + abs(gradient.y)) * texel;
    float sum = 0.0;
    int taps = 0;
    for (int y = -radius; y <= radius; ++y)
        for (int x = -radius; x <= radius; ++x) {
            vec2 offset = vec2(x, y) * texel;
            float reference = uvz.z + dot(gradient, offset) - slack;
            sum += texture(tessera_shadow2D, vec4(uvz.xy + offset, layer, reference));
            ++taps;
        }
    return sum / float(taps);
}

// Distance from the light to where the ray along d meets the receiver plane (normal N, dot(centre ray, N) =
// along), kept near the centre's where the plane is edge-on.
float tessera_planeDistance(vec3 d, vec3 N, float along) {
    float denominator = dot(d, N);
    float t = denominator < -1e-6 ? along / denominator : 1.0;
    return clamp(t, 0.5, 2.0) * length(d);
}

// A cube map of linear distances / far, for the receiver point Q (already biased) on a plane with normal N.
float tessera_shadowCubeLookup(int slot, vec3 lightPosition, vec3 Q, vec3 N, float far, int radius, float texel) {
    vec3 direction = Q - lightPosition;
    float distance = length(direction);
    vec3 u, v;
    tessera_shadowBasis(direction / max(distance, 1e-6), u, v);
    // One texel of the face the direction falls on, at the direction's major-axis distance.
    vec3 a = abs(direction);
    float step = 2.0 * texel * max(a.x, max(a.y, a.z));
    float along = dot(direction, N);  // < 0 where the plane faces the light
    // The receiver-side slope bias, as for 2D maps: the plane's distance change over one texel each way.
    float slack = min(abs(tessera_planeDistance(direction + u * step, N, along) - distance) +
                      abs(tessera_planeDistance(direction + v * step, N, along) - distance), 8.0 * step);
    float sum = 0.0;
    int taps = 0;
    for (int y = -radius; y <= radius; ++y)
        for (int x = -radius; x <= radius; ++x) {
            vec3 d = direction + (u * float(x) + v * float(y)) * step;
            sum += texture(tessera_shadowCube, vec4(d, float(slot)), (tessera_planeDistance(d, N, along) - slack) / far);
            ++taps;
        }
    return sum / float(taps);
}

float tessera_shadowCascaded(TesseraLight light, vec3 P, vec3 N, vec3 L) {
    int count = int(light.shadowBias.z + 0.5);
    int first = int(light.shadowBias.w + 0.5);
    int radius = int(light.shadowParams.y + 0.5);
    float viewDepth = -(frame.view * vec4(P, 1.0)).z;
    for (int c = 0; c < count; ++c) {
        TesseraCascade cascade = lights.cascades[first + c];
        if (viewDepth > cascade.info.x) continue;
        float texelWorld = cascade.info.y;
        vec3 Q = P + N * (light.shadowBias.x * texelWorld) + L * light.shadowParams.x;
        float near = tessera_shadow2DLookup(cascade.matrix, cascade.info.w, Q, N, L, texelWorld, radius, light.shadowParams.z);
        if (c + 1 == count || viewDepth <= cascade.info.z) return near;
        // The last part of a cascade fades into the next one, so the border shows no seam.
        TesseraCascade next = lights.cascades[first + c + 1];
        vec3 Qn = P + N * (light.shadowBias.x * next.info.y) + L * light.shadowParams.x;
        float far = tessera_shadow2DLookup(next.matrix, next.info.w, Qn, N, L, next.info.y, radius, light.shadowParams.z);
        return mix(near, far, (viewDepth - cascade.info.z) / max(cascade.info.x - cascade.info.z, 1e-6));
    }
    return 1.0;  // beyond the last cascade
}

// 1 lit, 0 shadowed. N is the receiver's plane normal (tessera_receiverNormal).
float tessera_shadow(int i, vec3 P, vec3 N) {
    TesseraLight light = tessera_lightItems[i];
    if (light.spot.z < 0.0) return 1.0;
    int type = tessera_lightType(i);
    vec3 L = type == TESSERA_LIGHT_DIRECTIONAL ? -normalize(light.directionRange.xyz) : normalize(light.positionType.xyz - P);
    // Seen from the light: a surface lit from behind (a thin wall, a two-sided leaf) is biased off its lit side.
    if (dot(N, L) < 0.0) N = -N;
    float depthBias = light.shadowParams.x;
    int radius = int(light.shadowParams.y + 0.5);
    float texel = light.shadowParams.z;
    if (light.spot.w > 0.5) {
        vec3 a = abs(P - light.positionType.xyz);
        float texelWorld = light.shadowBias.y * max(a.x, max(a.y, a.z));
        vec3 Q = P + N * (light.shadowBias.x * texelWorld) + L * depthBias;
        if (length(Q - light.positionType.xyz) >= light.shadowParams.w) return 1.0;
        return tessera_shadowCubeLookup(int(light.spot.z + 0.5), light.positionType.xyz, Q, N, light.shadowParams.w, radius, texel);
    }
    if (light.shadowBias.z > 0.5) return tessera_shadowCascaded(light, P, N, L);
    float texelWorld = light.shadowBias.y;
    if (type == TESSERA_LIGHT_SPOT) texelWorld *= max(dot(P - light.positionType.xyz, normalize(light.directionRange.xyz)), 0.0);
    vec3 Q = P + N * (light.shadowBias.x * texelWorld) + L * depthBias;
    return tessera_shadow2DLookup(light.shadowMatrix, light.spot.z, Q, N, L, max(texelWorld, 1e-4), radius, texel);
}
#endif
