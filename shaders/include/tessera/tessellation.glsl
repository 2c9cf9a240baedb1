// Tessellation factors shared by every tessellated effect (terrain, ocean). Factors depend only on the two
// undisplaced corner positions of an edge, so the two patches sharing it compute the same value: no cracks.
// Everything an edge's factor or an edge point's position depends on is `precise`, and edge points are
// computed from their edge's corners only: a compiler may fuse multiply-adds differently at each inlined call
// site, and an ulp of disagreement between two patches is enough to miss a pixel. (These are defensive: the
// cracks actually measured on llvmpipe came from filtered texture fetches, see heightmap.glsl.)
#ifndef TESSERA_TESSELLATION_GLSL
#define TESSERA_TESSELLATION_GLSL
#include "tessera/frame.glsl"

// Seed mode: linear in the edge midpoint's distance, (minDistance -> maxFactor) .. (maxDistance -> minFactor).
float tessera_distanceFactor(vec3 a, vec3 b, vec4 distances) {
    precise vec3 mid = (a + b) * 0.5;
    precise float d = distance(mid, frame.cameraPosition.xyz);
    precise float t = clamp((d - distances.x) / max(distances.y - distances.x, 1e-4), 0.0, 1.0);
    precise float f = distances.w * (1.0 - t) + distances.z * t;
    return f;
}

// Screen-space mode: the edge's projected length (as a sphere around it, so it is view-direction stable)
// divided by the wanted length in pixels.
float tessera_screenFactor(vec3 a, vec3 b, float targetPixels, vec2 factorRange) {
    precise vec3 center = (a + b) * 0.5;
    precise float diameter = distance(a, b);
    precise vec4 clip = frame.cameraViewProjection * vec4(center, 1.0);
    // projection[1][1] is cot(fov/2); pixels = diameter * cot * height / (2 w)
    precise float w = max(abs(clip.w), 1e-3);
    precise float pixels = diameter * frame.projection[1][1] * frame.cameraViewport.y * 0.5 / w;
    precise float f = clamp(pixels / max(targetPixels, 0.5), factorRange.x, factorRange.y);
    return f;
}

float tessera_edgeFactor(vec3 a, vec3 b, int mode, vec4 distances, float targetPixels) {
    if (mode == 1) return tessera_screenFactor(a, b, targetPixels, distances.zw);
    return tessera_distanceFactor(a, b, distances);
}

// True when the box lies wholly outside one plane of the camera frustum (the patch then gets factor 0). With
// `depth_clamp` in the effect's state (TESSERA_DEPTH_CLAMP) the far plane clips nothing, so it culls nothing.
bool tessera_boxOutsideView(vec3 lo, vec3 hi) {
#if defined(TESSERA_PASS_SHADOW_ANY)
    // Shadow passes see from the light; culling by the camera would drop casters the camera cannot see.
    return false;
#else
    int outside[6] = int[6](0, 0, 0, 0, 0, 0);
    for (int i = 0; i < 8; ++i) {
        vec3 corner = vec3((i & 1) != 0 ? hi.x : lo.x, (i & 2) != 0 ? hi.y : lo.y, (i & 4) != 0 ? hi.z : lo.z);
        vec4 c = frame.cameraViewProjection * vec4(corner, 1.0);
        outside[0] += c.x < -c.w ? 1 : 0;
        outside[1] += c.x > c.w ? 1 : 0;
        outside[2] += c.y < -c.w ? 1 : 0;
        outside[3] += c.y > c.w ? 1 : 0;
        outside[4] += c.z < -c.w ? 1 : 0;
        outside[5] += c.z > c.w ? 1 : 0;
    }
#if defined(TESSERA_DEPTH_CLAMP)
    const int planes = 5;
#else
    const int planes = 6;
#endif
    for (int p = 0; p < planes; ++p)
        if (outside[p] == 8) return true;
    return false;
#endif
}

// Bilinear interpolation over a quad patch that is bit-identical on shared edges: a point on an edge is
// computed from that edge's two corners only, in the order both neighbouring patches see them. (A nested
// mix() is a + t(b - a) and does not return b exactly at t = 1, which left pixel-sized cracks.)
// The tessellator may hand two patches the same edge point as x and 1 - x computed separately (an ulp
// apart) or as 0.99999994 instead of 1. Snapping to its 16.16 fixed-point grid makes them identical.
vec2 tessera_snapTessCoord(vec2 t) { return round(t * 65536.0) / 65536.0; }
vec3 tessera_edgeLerp(vec3 a, vec3 b, float t) {
    precise vec3 p = a * (1.0 - t) + b * t;
    return p;
}
vec2 tessera_edgeLerp(vec2 a, vec2 b, float t) {
    precise vec2 p = a * (1.0 - t) + b * t;
    return p;
}
// GLSL has no templates: one definition for vec2 (uv) and vec3 (positions).
#define TESSERA_DEFINE_PATCH_LERP(T)                                                       \
    T tessera_patchLerp(T p0, T p1, T p2, T p3, vec2 t) {                                  \
        t = tessera_snapTessCoord(t);                                                      \
        if (t.y == 0.0) return tessera_edgeLerp(p0, p1, t.x);                              \
        if (t.y == 1.0) return tessera_edgeLerp(p3, p2, t.x);                              \
        if (t.x == 0.0) return tessera_edgeLerp(p0, p3, t.y);                              \
        if (t.x == 1.0) return tessera_edgeLerp(p1, p2, t.y);                              \
        return tessera_edgeLerp(tessera_edgeLerp(p0, p1, t.x), tessera_edgeLerp(p3, p2, t.x), t.y); \
    }
TESSERA_DEFINE_PATCH_LERP(vec3)
TESSERA_DEFINE_PATCH_LERP(vec2)

#if defined(TESSERA_STAGE_TESS_CONTROL)
// Writes the quad's factors. p0..p3 in the engine's patch order: (0,0) (1,0) (1,1) (0,1).
// displacement: how far the evaluation stage may move a point (bounds for culling).
void tessera_quadFactors(vec3 p0, vec3 p1, vec3 p2, vec3 p3, float displacement, int mode, vec4 distances, float targetPixels) {
    vec3 lo = min(min(p0, p1), min(p2, p3)) - vec3(displacement);
    vec3 hi = max(max(p0, p1), max(p2, p3)) + vec3(displacement);
    if (tessera_boxOutsideView(lo, hi)) {
        gl_TessLevelOuter[0] = gl_TessLevelOuter[1] = gl_TessLevelOuter[2] = gl_TessLevelOuter[3] = 0.0;
        gl_TessLevelInner[0] = gl_TessLevelInner[1] = 0.0;
        return;
    }
    // Quad domain edges: outer[0] u=0 (p0-p3), outer[1] v=0 (p0-p1), outer[2] u=1 (p1-p2), outer[3] v=1 (p3-p2).
    precise float e0 = tessera_edgeFactor(p0, p3, mode, distances, targetPixels);
    precise float e1 = tessera_edgeFactor(p0, p1, mode, distances, targetPixels);
    precise float e2 = tessera_edgeFactor(p1, p2, mode, distances, targetPixels);
    precise float e3 = tessera_edgeFactor(p3, p2, mode, distances, targetPixels);
    gl_TessLevelOuter[0] = e0;
    gl_TessLevelOuter[1] = e1;
    gl_TessLevelOuter[2] = e2;
    gl_TessLevelOuter[3] = e3;
    gl_TessLevelInner[0] = (e1 + e3) * 0.5;  // along u
    gl_TessLevelInner[1] = (e0 + e2) * 0.5;  // along v
}
#endif
#endif
