// One level of the GGX-prefiltered environment (the split sum's first factor, Karis 2013), with N = V = R:
// radiance averaged over GGX-sampled directions weighted by N.L. Each sample reads the source cube's mip
// whose texels cover the sample's share of the lobe (Colbert and Krivanek, GPU Gems 3 ch. 20), so a few
// samples give no fireflies from small bright sources. tests/gl/environment_test.cpp compares it with a
// brute-force integral over every source texel.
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
