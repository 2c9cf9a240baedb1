#pragma once
// CPU references for the PBR material (tests/gl/pbr_test.cpp), in double precision and computed another way
// than the GPU: the split-sum terms by midpoint quadrature over the hemisphere of light directions (the GPU
// importance-samples half vectors), and the BRDF from the glTF spec's appendix B formulas written out here.
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include <glm/glm.hpp>

namespace tessera::testing::pbr {

inline constexpr double kPi = 3.14159265358979323846;

inline double distributionGgx(double NoH, double a) {
    const double a2 = a * a, f = NoH * NoH * (a2 - 1.0) + 1.0;
    return a2 / (kPi * f * f);
}

// Height-correlated Smith G2 / (4 N.L N.V) (Heitz 2014, eq. 99 with the GGX Lambda).
inline double visibility(double NoV, double NoL, double a) {
    const double a2 = a * a;
    const double lambdaV = (-1.0 + std::sqrt(1.0 + a2 * (1.0 - NoV * NoV) / (NoV * NoV))) * 0.5;
    const double lambdaL = (-1.0 + std::sqrt(1.0 + a2 * (1.0 - NoL * NoL) / (NoL * NoL))) * 0.5;
    return 1.0 / (1.0 + lambdaV + lambdaL) / (4.0 * NoL * NoV);
}

inline glm::dvec3 schlick(double VoH, const glm::dvec3& f0) { return f0 + (glm::dvec3(1.0) - f0) * std::pow(1.0 - VoH, 5.0); }

// A and B of the split sum for N.V and perceptual roughness: integrals of D V (1 - Fc) N.L and D V Fc N.L over
// light directions, by the midpoint rule in (theta, phi) on the hemisphere (the integrand is symmetric in phi).
// The grid follows the lobe's width: 800 / roughness steps in theta (at least 800, at most 3200), a quarter of
// that in phi, which converges to 1e-3 for roughness >= 0.25 at N.V down to 0.05 (a coarser grid did not).
// The integral over the hemisphere of light directions of f(L, H) (H the half vector with V at N.V), by the
// midpoint rule in (theta, phi): the integrand is symmetric in phi, so phi covers half the circle, twice.
template <typename T, typename F>
T hemisphereIntegral(double NoV, int thetaSteps, int phiSteps, F f) {
    const glm::dvec3 V(std::sqrt(1.0 - NoV * NoV), 0.0, NoV);
    T sum(0.0);
    const double dTheta = 0.5 * kPi / thetaSteps, dPhi = kPi / phiSteps;
    for (int i = 0; i < thetaSteps; ++i) {
        const double theta = (i + 0.5) * dTheta, sinTheta = std::sin(theta), cosTheta = std::cos(theta);
        for (int j = 0; j < phiSteps; ++j) {
            const double phi = (j + 0.5) * dPhi;
            const glm::dvec3 L(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta);
            sum += f(L, glm::normalize(V + L)) * (sinTheta * dTheta * dPhi * 2.0);
        }
    }
    return sum;
}

inline glm::dvec2 dfgQuadrature(double NoV, double roughness) {
    const int thetaSteps = static_cast<int>(std::clamp(800.0 / std::max(roughness, 0.01), 800.0, 3200.0));
    const double a = roughness * roughness;
    const glm::dvec3 V(std::sqrt(1.0 - NoV * NoV), 0.0, NoV);
    return hemisphereIntegral<glm::dvec2>(NoV, thetaSteps, thetaSteps / 4, [&](const glm::dvec3& L, const glm::dvec3& H) {
        const double Fc = std::pow(1.0 - glm::dot(V, H), 5.0);
        return glm::dvec2(1.0 - Fc, Fc) * (distributionGgx(H.z, a) * visibility(NoV, L.z, a) * L.z);
    });
}

// KHR_materials_sheen, written from the papers: the "Charlie" distribution (Estevez and Kulla 2017, "Production
// Friendly Microfacet Sheen BRDF") D(h) = (2 + 1/a) sin(theta_h)^(1/a) / (2 pi) with a = roughness^2, and their
// visibility 1 / ((1 + Lambda(N.V) + Lambda(N.L)) 4 N.V N.L), Lambda from the paper's fitted curve (its table of
// five coefficients, interpolated in (1 - a)^2), evaluated as the paper says: directly below cos 0.5, mirrored above.
inline double sheenDistribution(double NoH, double roughness) {
    const double a = std::max(roughness * roughness, 1e-6), sin2 = std::max(1.0 - NoH * NoH, 0.0);
    return (2.0 + 1.0 / a) * std::pow(sin2, 0.5 / a) / (2.0 * kPi);
}
inline double sheenLambdaCurve(double x, double a) {
    const double t = (1.0 - a) * (1.0 - a);
    const double c[5] = {21.5473 + (25.3245 - 21.5473) * t, 3.82987 + (3.32435 - 3.82987) * t, 0.19823 + (0.16801 - 0.19823) * t,
                         -1.97760 + (-1.27393 + 1.97760) * t, -4.32054 + (-4.85967 + 4.32054) * t};
    return c[0] / (1.0 + c[1] * std::pow(x, c[2])) + c[3] * x + c[4];
}
inline double sheenLambda(double cosTheta, double a) {
    return cosTheta < 0.5 ? std::exp(sheenLambdaCurve(cosTheta, a)) : std::exp(2.0 * sheenLambdaCurve(0.5, a) - sheenLambdaCurve(1.0 - cosTheta, a));
}
inline double sheenVisibility(double NoV, double NoL, double roughness) {
    const double a = std::max(roughness * roughness, 1e-6);
    return std::clamp(1.0 / ((1.0 + sheenLambda(NoV, a) + sheenLambda(NoL, a)) * 4.0 * NoV * NoL), 0.0, 1.0);
}
// The sheen lobe's directional albedo for a white sheen: the integral of D V N.L over the hemisphere (midpoint rule;
// the lobe is broad, 400 x 200 steps converge to 1e-4).
inline double sheenAlbedoQuadrature(double NoV, double roughness) {
    return hemisphereIntegral<double>(NoV, 400, 200, [&](const glm::dvec3& L, const glm::dvec3& H) {
        return sheenDistribution(H.z, roughness) * sheenVisibility(NoV, L.z, roughness) * L.z;
    });
}

// The same, interpolated linearly between quadratures at N.V = k / 256 (each computed once per roughness).
inline double sheenAlbedo(double NoV, double roughness) {
    static std::map<std::pair<double, int>, double> cache;
    const double x = std::clamp(NoV, 1.0 / 256.0, 1.0) * 256.0;
    const int k = std::min(static_cast<int>(x), 255);
    auto at = [&](int i) {
        const auto key = std::make_pair(roughness, i);
        if (auto it = cache.find(key); it != cache.end()) return it->second;
        return cache[key] = sheenAlbedoQuadrature(i / 256.0, roughness);
    };
    return at(k) + (at(k + 1) - at(k)) * (x - k);
}

struct Material {
    glm::dvec3 baseColor{1.0};
    double metallic = 0.0;
    double roughness = 0.5;  // perceptual
    double clearcoat = 0.0;  // KHR_materials_clearcoat strength (0: no coat)
    double clearcoatRoughness = 0.0;
    // KHR_materials_ior / KHR_materials_specular (the defaults are the core material's).
    double ior = 1.5;
    double specularFactor = 1.0;
    glm::dvec3 specularColor{1.0};
    // KHR_materials_sheen (black: none)
    glm::dvec3 sheenColor{0.0};
    double sheenRoughness = 0.0;
};

// The dielectric's reflectance at normal incidence, KHR_materials_specular: ((ior - 1) / (ior + 1))^2 tinted, at most 1.
inline glm::dvec3 dielectricF0(const Material& m) {
    const double r = (m.ior - 1.0) / (m.ior + 1.0);
    return glm::min(glm::dvec3(r * r) * m.specularColor, glm::dvec3(1.0));
}

// BRDF times N.L for one light direction (no energy compensation), glTF appendix B: the metal's Fresnel with
// f0 = base colour, the dielectric's with f0 from dielectricF0 and both ends scaled by the specular factor
// (KHR_materials_specular's dielectric_brdf = fresnel_mix), the two BRDFs mixed by metalness.
inline glm::dvec3 shade(const Material& m, const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& L) {
    const double NoL = glm::dot(N, L);
    if (NoL <= 0.0) return glm::dvec3(0.0);
    const double NoV = std::max(glm::dot(N, V), 1e-4);
    const double a = std::pow(std::max(m.roughness, 0.045), 2.0);
    const glm::dvec3 H = glm::normalize(V + L);
    const double NoH = glm::dot(N, H), VoH = glm::dot(V, H);
    const double lobe = distributionGgx(NoH, a) * visibility(NoV, NoL, a);
    const glm::dvec3 dielectricF = m.specularFactor * schlick(VoH, dielectricF0(m));
    const glm::dvec3 dielectric = m.baseColor / kPi * (glm::dvec3(1.0) - dielectricF) + lobe * dielectricF;
    const glm::dvec3 metal = lobe * schlick(VoH, m.baseColor);
    glm::dvec3 base = glm::mix(dielectric, metal, m.metallic) * NoL;
    if (m.sheenColor != glm::dvec3(0.0)) {
        // KHR_materials_sheen: the sheen lobe over the base, which is scaled by what the sheen's albedo leaves, the
        // smaller of its value at N.V and at N.L.
        const double peak = std::max({m.sheenColor.x, m.sheenColor.y, m.sheenColor.z});
        const double r = std::max(m.sheenRoughness, 0.07);
        const double scale = std::min(1.0 - peak * sheenAlbedo(NoV, r), 1.0 - peak * sheenAlbedo(NoL, r));
        base = base * scale + m.sheenColor * sheenDistribution(NoH, r) * sheenVisibility(NoV, NoL, r) * NoL;
    }
    if (m.clearcoat <= 0.0) return base;
    // The coat (glTF KHR_materials_clearcoat): a dielectric GGX lobe with Kelemen's visibility 1 / (4 (V.H)^2)
    // on the same normal, and the base attenuated by the coat's Fresnel.
    const double ac = std::pow(std::max(m.clearcoatRoughness, 0.045), 2.0);
    const double Fc = schlick(VoH, glm::dvec3(0.04)).x * m.clearcoat;
    const double coat = distributionGgx(NoH, ac) * 0.25 / (VoH * VoH) * Fc * NoL;
    return base * (1.0 - Fc) + glm::dvec3(coat);
}

}  // namespace tessera::testing::pbr
