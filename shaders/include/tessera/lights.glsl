// The scene's lights (LightData in engine/render blocks.hpp, one storage buffer), the light block
// (LightsBlock: ambient, cascades, environment, clusters), the loop every lit effect runs over the lights that
// reach a point, and the one place light falloff is computed.
//
// The loop, as every lit effect writes it (README "Many lights"):
//     TesseraLightLoop loop = tessera_lightsAt(P);
//     for (int k = 0; k < loop.count; ++k) {
//         int i = tessera_lightIndex(loop, k);
//         vec3 L;
//         vec3 radiance = tessera_lightIncoming(i, P, L);
//         ...
//     }
// With clustered lighting it visits the directional lights and the point and spot lights listed for P's
// cluster; with the reference method (the seed's loop) every light of the scene. Either way a light that does
// not reach P gives zero radiance, so both give the same sum.
#ifndef TESSERA_LIGHTS_GLSL
#define TESSERA_LIGHTS_GLSL
#define TESSERA_LIGHT_DIRECTIONAL 0
#define TESSERA_LIGHT_POINT 1
#define TESSERA_LIGHT_SPOT 2

struct TesseraLight {
    vec4 positionType;    // xyz position, w type
    vec4 directionRange;  // xyz direction the light points to, w range
    vec4 colorPower;      // rgb colour, w power
    vec4 attenuation;     // constant, linear, quadratic
    vec4 spot;            // cos(inner half angle), cos(outer half angle), shadow slot (-1 none), shadow kind (0 2D, 1 cube)
    vec4 shadowParams;    // depth bias (m), pcf radius, 1 / map size, far plane
    vec4 shadowBias;      // normal bias (texels), world size of a texel (see blocks.hpp), cascade count, first cascade
    mat4 shadowMatrix;
};

#define TESSERA_MAX_CASCADE_SLOTS 8
struct TesseraCascade {
    mat4 matrix;
    vec4 info;  // far end (view depth), world size of a texel, view depth where blending starts, array layer
};

layout(std430, binding = 5) readonly buffer TesseraLightList {
    TesseraLight tessera_lightItems[];
};

#define TESSERA_LIGHTING_REFERENCE 0
#define TESSERA_LIGHTING_CLUSTERED 1
layout(std140) uniform Lights {
    ivec4 count;            // x: lights, y: directional lights, z: method (TESSERA_LIGHTING_*), w: cluster capacity
    ivec4 directional[2];   // the directional lights' indices, 4 per vector
    ivec4 clusterGrid;      // tiles across, tiles down, depth slices, clusters
    vec4 clusterDepth;      // near, far, slices / log(far / near), unused
    mat4 clusterView;       // the camera the clusters were built for
    mat4 clusterProjection;
    mat4 clusterInverseProjection;
    vec4 ambient;
    TesseraCascade cascades[TESSERA_MAX_CASCADE_SLOTS];
    vec4 environment;       // x: last level of the prefiltered map, w: 1 when the scene has an environment
    vec4 environmentSH[9];  // irradiance: E(n) = sum of environmentSH[i].rgb * Y_i(n) (tessera/environment.glsl)
    vec4 sun;               // xyz towards the sun the sky follows, w: cos of its disc's radius (> 1: no disc)
    vec4 sunRadiance;       // rgb: radiance of the disc
    vec4 fog;               // x: density per metre at height y, z: 1 / falloff (0: uniform), w: 1 when on (tessera/fog.glsl)
    vec4 fogColor;          // rgb: tint of the light it scatters
} lights;

// Each cluster's list: counts first (one per cluster, at most the capacity), then `capacity` light indices
// per cluster (engine/render light_clusters.hpp writes it, shaders/engine/cluster_lights.comp).
#ifndef TESSERA_CLUSTER_WRITER
layout(std430, binding = 6) readonly buffer TesseraClusterList {
    uint tessera_clusterData[];
};

// The cluster holding world point P (clamped into the grid): tile from P's projection, slice from its view depth.
int tessera_clusterAt(vec3 P) {
    vec4 view = lights.clusterView * vec4(P, 1.0);
    vec4 clip = lights.clusterProjection * view;
    vec2 ndc = clip.w > 0.0 ? clip.xy / clip.w : vec2(0.0);
    ivec2 tile = clamp(ivec2(floor((ndc * 0.5 + 0.5) * vec2(lights.clusterGrid.xy))), ivec2(0), lights.clusterGrid.xy - 1);
    float depth = max(-view.z, lights.clusterDepth.x);
    int slice = clamp(int(floor(log(depth / lights.clusterDepth.x) * lights.clusterDepth.z)), 0, lights.clusterGrid.z - 1);
    return (slice * lights.clusterGrid.y + tile.y) * lights.clusterGrid.x + tile.x;
}

struct TesseraLightLoop {
    int count;  // lights to visit
    int base;   // clustered: where the cluster's indices start in tessera_clusterData; -1: the reference loop
};

TesseraLightLoop tessera_lightsAt(vec3 P) {
    if (lights.count.z != TESSERA_LIGHTING_CLUSTERED) return TesseraLightLoop(lights.count.x, -1);
    int cluster = tessera_clusterAt(P);
    int listed = int(tessera_clusterData[cluster]);
    return TesseraLightLoop(lights.count.y + listed, lights.clusterGrid.w + cluster * lights.count.w);
}

int tessera_lightIndex(TesseraLightLoop loop, int k) {
    if (loop.base < 0) return k;
    if (k < lights.count.y) return lights.directional[k >> 2][k & 3];
    return int(tessera_clusterData[loop.base + k - lights.count.y]);
}
#endif  // TESSERA_CLUSTER_WRITER

int tessera_lightType(int i) { return int(tessera_lightItems[i].positionType.w + 0.5); }

// Direction from the surface to the light (unit) and the light's unshadowed radiance reaching P.
vec3 tessera_lightIncoming(int i, vec3 P, out vec3 L) {
    TesseraLight light = tessera_lightItems[i];
    vec3 radiance = light.colorPower.rgb * light.colorPower.w;
    int type = tessera_lightType(i);
    if (type == TESSERA_LIGHT_DIRECTIONAL) {
        L = -normalize(light.directionRange.xyz);
        return radiance;
    }
    vec3 toLight = light.positionType.xyz - P;
    float d = length(toLight);
    L = toLight / max(d, 1e-5);
    float falloff = 1.0 / max(light.attenuation.x + light.attenuation.y * d + light.attenuation.z * d * d, 1e-5);
    // Smooth window so a light's influence ends at its range (shadow maps end there too).
    float window = clamp(1.0 - pow(d / light.directionRange.w, 4.0), 0.0, 1.0);
    falloff *= window * window;
    if (type == TESSERA_LIGHT_SPOT) {
        float cosAngle = dot(-L, normalize(light.directionRange.xyz));
        falloff *= smoothstep(light.spot.y, light.spot.x, cosAngle);
    }
    return radiance * falloff;
}
#endif
