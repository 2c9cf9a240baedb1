// Light assignment for clustered lighting (engine/render light_clusters.hpp). Invocation c handles cluster c:
// the part of the camera's view between two exponential depth slices and inside one screen tile, bounded by
// the box of its 8 corners in view space. It lists, in scene order, every point and spot light whose volume
// touches that box: the sphere of its range, or for a spot the smallest sphere around its cone. The lights are
// read in batches of 64 into shared memory, each moved to view space once per batch and tested once against
// the box around all 64 clusters of the work group; only those that touch it are tested per cluster.
#define TESSERA_CLUSTER_WRITER
#include "tessera/lights.glsl"

layout(local_size_x = 64) in;

layout(std430, binding = 6) writeonly buffer TesseraClusterList {
    uint tessera_clusterData[];  // counts (one per cluster), then `capacity` indices per cluster
};
layout(std430, binding = 7) buffer TesseraClusterStats {
    uint statListed;       // indices written
    uint statMost;         // the most lights that reached one cluster
    uint statOverflowing;  // clusters with more lights than the capacity
    uint statUnused;
};

shared vec4 batchSphere[64];  // view-space centre and radius; radius < 0: not a point or spot light
shared int batchTouches[64];  // 1: the light touches the work group's box
shared int batchList[64];     // the batch's lights that do, in scene order
shared int batchCount;
shared vec3 groupLo[64], groupHi[64];  // the work group's box (a reduction of its clusters' boxes)

// The point of the view-space line through NDC (x, y), from the near plane to the far plane, at view depth `depth`
// (perspective and orthographic projections alike).
vec3 viewPoint(vec2 ndc, float depth) {
    vec4 a = lights.clusterInverseProjection * vec4(ndc, -1.0, 1.0);
    vec4 b = lights.clusterInverseProjection * vec4(ndc, 1.0, 1.0);
    a.xyz /= a.w;
    b.xyz /= b.w;
    float t = (-depth - a.z) / (b.z - a.z);
    return mix(a.xyz, b.xyz, t);
}

// The bounding sphere of light j's volume in view space (radius -1 for directional lights).
vec4 lightSphere(int j) {
    TesseraLight light = tessera_lightItems[j];
    int type = int(light.positionType.w + 0.5);
    if (type == TESSERA_LIGHT_DIRECTIONAL) return vec4(0.0, 0.0, 0.0, -1.0);
    vec3 centre = light.positionType.xyz;
    float range = light.directionRange.w;
    float radius = range;
    if (type == TESSERA_LIGHT_SPOT) {
        // The cone of half angle t out to the range: for t <= 45 degrees the sphere through the apex and the
        // rim, else the one around the rim (its centre at range cos t); beyond 90 degrees the whole sphere.
        float cosOuter = light.spot.y;
        vec3 axis = normalize(light.directionRange.xyz);
        if (cosOuter >= 0.70710678) {
            radius = range / (2.0 * cosOuter);
            centre += axis * radius;
        } else if (cosOuter > 0.0) {
            radius = range * sqrt(max(1.0 - cosOuter * cosOuter, 0.0));
            centre += axis * (range * cosOuter);
        }
    }
    // A little slack so rounding at cluster borders never drops a light (its contribution there is ~0).
    return vec4((lights.clusterView * vec4(centre, 1.0)).xyz, radius * 1.001 + 1e-4);
}

void main() {
    int total = lights.clusterGrid.w;
    int cluster = int(gl_GlobalInvocationID.x);
    bool inGrid = cluster < total;
    int c = min(cluster, total - 1);
    ivec3 grid = lights.clusterGrid.xyz;
    int tx = c % grid.x, ty = (c / grid.x) % grid.y, tz = c / (grid.x * grid.y);
    // Slice k spans view depths near * exp(k / scale) .. near * exp((k + 1) / scale), as tessera_clusterAt finds them.
    float nearPlane = lights.clusterDepth.x, scale = lights.clusterDepth.z;
    float z0 = nearPlane * exp(float(tz) / scale), z1 = nearPlane * exp(float(tz + 1) / scale);
    if (tz == 0) z0 = 0.0;  // everything in front of the first slice's far end lands in it
    if (tz == grid.z - 1) z1 = 1e20;  // and everything beyond the last slice in the last
    z0 *= 0.999;
    z1 *= 1.001;
    vec2 tile0 = vec2(tx, ty) / vec2(grid.xy) * 2.0 - 1.0, tile1 = vec2(tx + 1, ty + 1) / vec2(grid.xy) * 2.0 - 1.0;
    const float e = 1e-4;
    tile0 -= e;
    tile1 += e;
    vec3 lo = vec3(1e30), hi = vec3(-1e30);
    for (int i = 0; i < 8; ++i) {
        vec2 ndc = vec2((i & 1) != 0 ? tile1.x : tile0.x, (i & 2) != 0 ? tile1.y : tile0.y);
        vec3 p = viewPoint(ndc, (i & 4) != 0 ? z1 : max(z0, 1e-6));
        lo = min(lo, p);
        hi = max(hi, p);
    }

    uint id = gl_LocalInvocationIndex;
    groupLo[id] = inGrid ? lo : vec3(1e30);
    groupHi[id] = inGrid ? hi : vec3(-1e30);
    barrier();
    for (uint stride = 32u; stride > 0u; stride >>= 1u) {
        if (id < stride) {
            groupLo[id] = min(groupLo[id], groupLo[id + stride]);
            groupHi[id] = max(groupHi[id], groupHi[id + stride]);
        }
        barrier();
    }
    vec3 groupMin = groupLo[0], groupMax = groupHi[0];

    uint capacity = uint(lights.count.w);
    uint base = uint(total) + uint(c) * capacity;
    uint found = 0u;
    int lightCount = lights.count.x;
    for (int first = 0; first < lightCount; first += 64) {
        int j = first + int(id);
        vec4 s = j < lightCount ? lightSphere(j) : vec4(0.0, 0.0, 0.0, -1.0);
        vec3 toGroup = clamp(s.xyz, groupMin, groupMax) - s.xyz;
        batchSphere[id] = s;
        batchTouches[id] = s.w >= 0.0 && dot(toGroup, toGroup) <= s.w * s.w ? 1 : 0;
        barrier();
        if (id == 0u) {  // compacted in order, so every cluster lists its lights in scene order
            int n = 0;
            for (int k = 0; k < 64; ++k)
                if (batchTouches[k] != 0) batchList[n++] = k;
            batchCount = n;
        }
        barrier();
        for (int k = 0; k < batchCount; ++k) {
            int slot = batchList[k];
            vec4 b = batchSphere[slot];
            vec3 d = clamp(b.xyz, lo, hi) - b.xyz;
            if (dot(d, d) > b.w * b.w) continue;
            if (inGrid && found < capacity) tessera_clusterData[base + found] = uint(first + slot);
            ++found;
        }
        barrier();
    }
    if (!inGrid) return;
    uint kept = min(found, capacity);
    tessera_clusterData[c] = kept;
    atomicAdd(statListed, kept);
    atomicMax(statMost, found);
    if (found > capacity) atomicAdd(statOverflowing, 1u);
}
