#pragma once
// CPU references for the PBR material (tests/gl/pbr_test.cpp), in double precision and computed another way
// than the GPU: the split-sum terms by midpoint quadrature over the hemisphere of light directions (the GPU
// importance-samples half vectors), and the BRDF from the glTF spec's appendix B formulas written out here.
#include <algorithm>
#include <cmath>
#include <complex>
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
    // KHR_materials_anisotropy: strength (0: none) and the direction's angle from the tangent (+X on the test quad).
    double anisotropy = 0.0;
    double anisotropyRotation = 0.0;
    // KHR_materials_diffuse_transmission (0: none)
    double diffuseTransmission = 0.0;
    glm::dvec3 diffuseTransmissionColor{1.0};
};

// The dielectric's reflectance at normal incidence, KHR_materials_specular: ((ior - 1) / (ior + 1))^2 tinted, at most 1.
inline glm::dvec3 dielectricF0(const Material& m) {
    const double r = (m.ior - 1.0) / (m.ior + 1.0);
    return glm::min(glm::dvec3(r * r) * m.specularColor, glm::dvec3(1.0));
}

// BRDF times N.L for one light direction (no energy compensation), glTF appendix B: the metal's Fresnel with
// f0 = base colour, the dielectric's with f0 from dielectricF0 and both ends scaled by the specular factor
// (KHR_materials_specular's dielectric_brdf = fresnel_mix), the two BRDFs mixed by metalness.
// KHR_materials_anisotropy's lobe, Heitz 2014 ("Understanding the masking-shadowing function", eq. 85 and 86 with
// anisotropic GGX): D = 1 / (pi at ab ((T.H / at)^2 + (B.H / ab)^2 + (N.H)^2)^2), Lambda(w) = (-1 + sqrt(1 + (at^2 (T.w)^2 +
// ab^2 (B.w)^2) / (N.w)^2)) / 2, and the height-correlated G2 / (4 N.L N.V); glTF's at = mix(alpha, 1, strength^2), ab = alpha.
inline double anisotropicLobe(const glm::dvec3& N, const glm::dvec3& T, const glm::dvec3& V, const glm::dvec3& L, double a, double strength) {
    const glm::dvec3 B = glm::cross(N, T), H = glm::normalize(V + L);
    const double at = a + (1.0 - a) * strength * strength, ab = std::max(a, 1e-3);
    const double e = std::pow(glm::dot(T, H) / at, 2.0) + std::pow(glm::dot(B, H) / ab, 2.0) + std::pow(glm::dot(N, H), 2.0);
    const double D = 1.0 / (kPi * at * ab * e * e);
    auto lambda = [&](const glm::dvec3& w) {
        const double c = glm::dot(N, w);
        return (-1.0 + std::sqrt(1.0 + (at * at * std::pow(glm::dot(T, w), 2.0) + ab * ab * std::pow(glm::dot(B, w), 2.0)) / (c * c))) * 0.5;
    };
    const double NoL = glm::dot(N, L), NoV = std::max(glm::dot(N, V), 1e-4);
    return D / ((1.0 + lambda(V) + lambda(L)) * 4.0 * NoL * NoV);
}

inline glm::dvec3 shade(const Material& m, const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& L) {
    const double NoL = glm::dot(N, L);
    const double NoV = std::max(glm::dot(N, V), 1e-4);
    if (NoL <= 0.0) {
        // KHR_materials_diffuse_transmission: a light behind the surface comes through on a Lambert lobe about -N of the
        // transmission colour, out through the front face's dielectric Fresnel (at the view).
        if (m.diffuseTransmission <= 0.0) return glm::dvec3(0.0);
        const glm::dvec3 out = glm::dvec3(1.0) - m.specularFactor * schlick(NoV, dielectricF0(m));
        return m.diffuseTransmissionColor * (m.diffuseTransmission * (1.0 - m.metallic) / kPi * -NoL) * out;
    }
    const double a = std::pow(std::max(m.roughness, 0.045), 2.0);
    const glm::dvec3 H = glm::normalize(V + L);
    const double NoH = glm::dot(N, H), VoH = glm::dot(V, H);
    const glm::dvec3 tangent(1.0, 0.0, 0.0), bitangent = glm::cross(N, tangent);
    const double lobe = m.anisotropy > 0.0
                            ? anisotropicLobe(N, tangent * std::cos(m.anisotropyRotation) + bitangent * std::sin(m.anisotropyRotation), V, L, a, m.anisotropy)
                            : distributionGgx(NoH, a) * visibility(NoV, NoL, a);
    const glm::dvec3 dielectricF = m.specularFactor * schlick(VoH, dielectricF0(m));
    const glm::dvec3 dielectric = m.baseColor / kPi * (glm::dvec3(1.0) - dielectricF) * (1.0 - m.diffuseTransmission) + lobe * dielectricF;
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

// KHR_materials_iridescence's answer computed another way: a film of index filmIor, `thickness` nanometres thick, on
// a dielectric of index baseIor, seen at cosTheta from air. Per wavelength (380 to 780 nm, 1 nm steps) the exact Airy
// reflectance |r|^2, r = (r12 + r23 e^{i delta}) / (1 + r12 r23 e^{i delta}) with Fresnel's amplitudes for s and p light
// (averaged), delta = 2 pi 2 n2 d cos(theta2) / lambda; weighted by the CIE 1931 colour matching functions (Wyman, Sloan
// and Shirley 2013's multi-lobe fit), to XYZ, to linear sRGB, each channel divided by a flat spectrum's (so no film is grey).
inline glm::dvec3 thinFilmReflectance(double filmIor, double thickness, double cosTheta, double baseIor) {
    auto lobe = [](double x, double mu, double below, double above) {
        const double t = (x - mu) / (x < mu ? below : above);
        return std::exp(-0.5 * t * t);
    };
    const glm::dmat3 xyzToRgb(3.2404542, -0.9692660, 0.0556434, -1.5371385, 1.8760108, -0.2040259, -0.4985314, 0.0415560, 1.0572252);
    const double sin1Sq = 1.0 - cosTheta * cosTheta;
    const double c2 = std::sqrt(1.0 - sin1Sq / (filmIor * filmIor)), c3 = std::sqrt(1.0 - sin1Sq / (baseIor * baseIor));
    const double n2 = filmIor, n3 = baseIor, c1 = cosTheta;
    const double r12[2] = {(c1 - n2 * c2) / (c1 + n2 * c2), (n2 * c1 - c2) / (n2 * c1 + c2)};
    const double r23[2] = {(n2 * c2 - n3 * c3) / (n2 * c2 + n3 * c3), (n3 * c2 - n2 * c3) / (n3 * c2 + n2 * c3)};
    glm::dvec3 xyz(0.0), white(0.0);
    for (double lambda = 380.0; lambda <= 780.0; lambda += 1.0) {
        const glm::dvec3 cmf(1.056 * lobe(lambda, 599.8, 37.9, 31.0) + 0.362 * lobe(lambda, 442.0, 16.0, 26.7) - 0.065 * lobe(lambda, 501.1, 20.4, 26.2),
                             0.821 * lobe(lambda, 568.8, 46.9, 40.5) + 0.286 * lobe(lambda, 530.9, 16.3, 31.1),
                             1.217 * lobe(lambda, 437.0, 11.8, 36.0) + 0.681 * lobe(lambda, 459.0, 26.0, 13.8));
        const double delta = 2.0 * kPi * 2.0 * n2 * thickness * c2 / lambda;
        const std::complex<double> z = std::polar(1.0, delta);
        double R = 0.0;
        for (int p = 0; p < 2; ++p) R += 0.5 * std::norm((r12[p] + r23[p] * z) / (1.0 + r12[p] * r23[p] * z));
        xyz += R * cmf;
        white += cmf;
    }
    return (xyzToRgb * xyz) / (xyzToRgb * white);
}

}  // namespace tessera::testing::pbr
