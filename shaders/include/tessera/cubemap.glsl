// Cube map texel directions and GGX importance sampling, shared by the environment builders
// (shaders/engine/env_*.comp). tests/gl/environment_test.cpp mirrors tessera_cubeDirection on the CPU.
#ifndef TESSERA_CUBEMAP_GLSL
#define TESSERA_CUBEMAP_GLSL

// The direction through (s, t) in -1..1 of cube face `face` (GL order +X, -X, +Y, -Y, +Z, -Z; the GL spec's
// table 8.19, with t growing with the image row).
vec3 tessera_cubeDirection(int face, vec2 st) {
    if (face == 0) return normalize(vec3(1.0, -st.y, -st.x));
    if (face == 1) return normalize(vec3(-1.0, -st.y, st.x));
    if (face == 2) return normalize(vec3(st.x, 1.0, st.y));
    if (face == 3) return normalize(vec3(st.x, -1.0, -st.y));
    if (face == 4) return normalize(vec3(st.x, -st.y, 1.0));
    return normalize(vec3(-st.x, -st.y, -1.0));
}

// The centre of texel `texel` of a face `size` texels wide, in -1..1.
vec2 tessera_cubeTexelSt(ivec2 texel, int size) { return (vec2(texel) + 0.5) / float(size) * 2.0 - 1.0; }

// Solid angle of that texel: (2 / size)^2 / (1 + s^2 + t^2)^(3/2).
float tessera_cubeTexelSolidAngle(vec2 st, int size) {
    float d = 1.0 + dot(st, st);
    float edge = 2.0 / float(size);
    return edge * edge / (d * sqrt(d));
}

vec2 tessera_hammersley(uint i, uint n) {
    uint bits = i;
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return vec2(float(i) / float(n), float(bits) * 2.3283064365386963e-10);
}

// A half vector drawn with density D(h) (n.h) around N, for GGX alpha `a`.
vec3 tessera_importanceSampleGgx(vec2 xi, float a, vec3 N) {
    float phi = 6.28318530718 * xi.x;
    float cosTheta = sqrt((1.0 - xi.y) / (1.0 + (a * a - 1.0) * xi.y));
    float sinTheta = sqrt(max(1.0 - cosTheta * cosTheta, 0.0));
    vec3 h = vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
    vec3 up = abs(N.z) < 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
    vec3 T = normalize(cross(up, N));
    vec3 B = cross(N, T);
    return normalize(T * h.x + B * h.y + N * h.z);
}

// Direction of an equirectangular image's pixel centre at uv (u: longitude from -Z through +X, v: from +Y
// down), and back. The rotation turns the image about +Y.
vec2 tessera_equirectUv(vec3 d) {
    return vec2(atan(d.x, -d.z) * 0.159154943 + 0.5, acos(clamp(d.y, -1.0, 1.0)) * 0.318309886);
}
#endif
