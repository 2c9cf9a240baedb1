// The split-sum DFG table of the PBR material (tessera/pbr.glsl): for N.V = u and perceptual roughness = v
// (texel centres), A = integral of (1 - Fc) f cos and B = integral of Fc f cos over the hemisphere, where f is
// GGX with height-correlated Smith visibility and Fc = (1 - V.H)^5, so a lobe with f0 reflects f0 A + B.
// Estimated by importance sampling the GGX normal distribution (Hammersley points). Built once at load.
// z: the directional albedo of KHR_materials_sheen's lobe (tessera/sheen.glsl) at sheen roughness v, for the
// albedo scaling of the layer under it; estimated with light directions spread evenly over the hemisphere.
#include "tessera/post_common.glsl"
#include "tessera/sheen.glsl"

const int kSamples = 2048;
const float kPi = 3.14159265358979;

vec2 hammersley(uint i, uint n) {
    uint bits = i;
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return vec2(float(i) / float(n), float(bits) * 2.3283064365386963e-10);
}

float visibility(float NoV, float NoL, float a) {
    float a2 = a * a;
    float lambdaV = NoL * sqrt((NoV - NoV * a2) * NoV + a2);
    float lambdaL = NoV * sqrt((NoL - NoL * a2) * NoL + a2);
    return 0.5 / max(lambdaV + lambdaL, 1e-9);
}

vec4 postMain(vec2 uv, ivec2 pixel) {
    float NoV = uv.x;
    float a = uv.y * uv.y;
    vec3 V = vec3(sqrt(1.0 - NoV * NoV), 0.0, NoV);
    vec2 sum = vec2(0.0);
    for (int i = 0; i < kSamples; ++i) {
        vec2 xi = hammersley(uint(i), uint(kSamples));
        float phi = 2.0 * kPi * xi.x;
        float cosTheta = sqrt((1.0 - xi.y) / (1.0 + (a * a - 1.0) * xi.y));
        float sinTheta = sqrt(1.0 - cosTheta * cosTheta);
        vec3 H = vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
        float VoH = dot(V, H);
        vec3 L = 2.0 * VoH * H - V;
        float NoL = L.z;
        if (NoL <= 0.0 || VoH <= 0.0) continue;
        // f cos / pdf with pdf = D N.H / (4 V.H): the distribution cancels.
        float weight = visibility(NoV, NoL, a) * NoL * 4.0 * VoH / H.z;
        float Fc = pow(clamp(1.0 - VoH, 0.0, 1.0), 5.0);
        sum += vec2(1.0 - Fc, Fc) * weight;
    }
    float sheen = 0.0;
    float sheenRoughness = max(uv.y, TESSERA_MIN_SHEEN_ROUGHNESS);
    for (int i = 0; i < kSamples; ++i) {
        vec2 xi = hammersley(uint(i), uint(kSamples));
        float phi = 2.0 * kPi * xi.x;
        // Uniform over the hemisphere (pdf 1 / 2 pi): the lobe of a sharp sheen seen at grazing lies at grazing light.
        float cosTheta = 1.0 - xi.y, sinTheta = sqrt(max(1.0 - cosTheta * cosTheta, 0.0));
        vec3 L = vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
        vec3 H = normalize(V + L);
        float NoL = max(cosTheta, 1e-4);
        sheen += 2.0 * kPi * tessera_sheenDistribution(H.z, sheenRoughness) * tessera_sheenVisibility(NoV, NoL, sheenRoughness) * NoL;
    }
    return vec4(sum / float(kSamples), sheen / float(kSamples), 1.0);
}

#include "tessera/post_compute.glsl"
