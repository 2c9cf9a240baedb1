// KHR_materials_sheen's lobe: the "Charlie" distribution of Estevez and Kulla ("Production Friendly Microfacet Sheen
// BRDF", 2017), D(h) = (2 + 1/a) sin(theta_h)^(1/a) / (2 pi) with a = roughness^2, and the visibility they fit,
// 1 / ((1 + Lambda(N.V) + Lambda(N.L)) 4 N.V N.L), Lambda from their curve (five coefficients interpolated in
// (1 - a)^2), used directly below a cosine of 0.5 and mirrored above it. Shared by the material (tessera/pbr.glsl)
// and the table of its albedo (shaders/engine/dfg_lut.comp); tests/gl/pbr_reference.hpp writes the same from the paper.
#ifndef TESSERA_SHEEN_GLSL
#define TESSERA_SHEEN_GLSL

const float TESSERA_MIN_SHEEN_ROUGHNESS = 0.07;  // the curve's fit ends there; sharper sheen is a spike at grazing

float tessera_sheenDistribution(float NoH, float roughness) {
    float a = roughness * roughness;
    float sin2 = max(1.0 - NoH * NoH, 0.0);
    return (2.0 + 1.0 / a) * pow(sin2, 0.5 / a) / (2.0 * 3.14159265358979);
}

float tessera_sheenLambdaCurve(float x, float a) {
    float t = (1.0 - a) * (1.0 - a);
    float c0 = mix(21.5473, 25.3245, t), c1 = mix(3.82987, 3.32435, t), c2 = mix(0.19823, 0.16801, t);
    float c3 = mix(-1.97760, -1.27393, t), c4 = mix(-4.32054, -4.85967, t);
    return c0 / (1.0 + c1 * pow(x, c2)) + c3 * x + c4;
}

float tessera_sheenLambda(float cosTheta, float a) {
    return cosTheta < 0.5 ? exp(tessera_sheenLambdaCurve(cosTheta, a)) : exp(2.0 * tessera_sheenLambdaCurve(0.5, a) - tessera_sheenLambdaCurve(1.0 - cosTheta, a));
}

float tessera_sheenVisibility(float NoV, float NoL, float roughness) {
    float a = roughness * roughness;
    return clamp(1.0 / ((1.0 + tessera_sheenLambda(NoV, a) + tessera_sheenLambda(NoL, a)) * 4.0 * NoV * NoL), 0.0, 1.0);
}
#endif
