// One level of the GGX-prefiltered environment (the split sum's first factor, Karis 2013), with N = V = R:
// radiance averaged over GGX-sampled directions weighted by N.L. Each sample reads the source cube's mip
// whose texels cover the sample's share of the lobe (Colbert and Krivanek, GPU Gems 3 ch. 20), so a few
// samples give no fireflies from small bright sources. tests/gl/environment_test.cpp compares it with a
// brute-force integral over every source texel.
// With `charlie` 1, a level of the sheen environment instead (KHR_materials_sheen, as the Khronos viewer prefilters
// it): the radiance averaged with weight D_charlie(N.H) N.L, H between N and L, over directions drawn with D's density
// (the lobe lies along the horizon of N, where GGX's importance sampling does not go).
#include "tessera/cubemap.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba16f) writeonly uniform imageCube tessera_cube;
uniform samplerCube tessera_source;

float ggx(float NoH, float a) {
    float a2 = a * a;
    float f = (NoH * a2 - NoH) * NoH + 1.0;
    return a2 / (3.14159265 * f * f);
}

void main() {
    int size = imageSize(tessera_cube).x;
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= size || id.y >= size) return;
    vec3 N = tessera_cubeDirection(id.z, tessera_cubeTexelSt(id.xy, size));
    float a = roughness * roughness;
    uint n = uint(samples);
    float sourceSize = float(textureSize(tessera_source, 0).x);
    float texelSolidAngle = 4.0 * 3.14159265 / (6.0 * sourceSize * sourceSize);
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    if (charlie > 0.5) {
        // D_charlie = (2 + 1/a) sin(theta_h)^(1/a) / 2 pi, a = roughness^2; with V = N, sin^2 theta_h = (1 - N.L) / 2, so
        // D is (1 - N.L)^k up to a constant, k = 1 / 2a. Directions are drawn with that density (N.L = 1 - (1 - xi)^(1/(k+1)),
        // the azimuth uniform) and weighted by N.L: the ring along the horizon where a smooth sheen's lobe lies gets the samples.
        float k = 0.5 / max(a, 1e-4);
        vec3 T = abs(N.z) < 0.999 ? normalize(cross(vec3(0.0, 0.0, 1.0), N)) : vec3(1.0, 0.0, 0.0);
        vec3 B = cross(N, T);
        for (uint i = 0u; i < n; ++i) {
            vec2 u = tessera_hammersley(i, n);
            float oneMinus = pow(1.0 - u.x, 1.0 / (k + 1.0));  // 1 - N.L
            float cosTheta = 1.0 - oneMinus, sinTheta = sqrt(max(1.0 - cosTheta * cosTheta, 0.0)), phi = 6.28318530718 * u.y;
            vec3 L = T * (sinTheta * cos(phi)) + B * (sinTheta * sin(phi)) + N * cosTheta;
            float pdf = (k + 1.0) * pow(oneMinus, k) / 6.28318530718;  // per steradian
            float lod = max(0.5 * log2(1.0 / (float(n) * pdf + 1e-6) / texelSolidAngle) + lodBias, 0.0);
            sum += textureLod(tessera_source, L, lod).rgb * cosTheta;
            weight += cosTheta;
        }
        imageStore(tessera_cube, id, vec4(sum / max(weight, 1e-30), 1.0));
        return;
    }
    for (uint i = 0u; i < n; ++i) {
        vec3 H = tessera_importanceSampleGgx(tessera_hammersley(i, n), a, N);
        float NoH = dot(N, H);
        vec3 L = 2.0 * NoH * H - N;
        float NoL = dot(N, L);
        if (NoL <= 0.0) continue;
        // pdf(L) = D(H) N.H / (4 V.H) = D / 4 with V = N.
        float pdf = ggx(max(NoH, 0.0), a) * 0.25;
        float sampleSolidAngle = 1.0 / (float(n) * pdf + 1e-6);
        float lod = max(0.5 * log2(sampleSolidAngle / texelSolidAngle) + lodBias, 0.0);
        sum += textureLod(tessera_source, L, lod).rgb * NoL;
        weight += NoL;
    }
    imageStore(tessera_cube, id, vec4(sum / max(weight, 1e-6), 1.0));
}
