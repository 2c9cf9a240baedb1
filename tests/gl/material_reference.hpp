#pragma once
// CPU reference of shaders/include/tessera/{brdf,lights}.glsl: the same formulas, in doubles.
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace tessera::testing {

struct ReferenceMaterial {
    glm::dvec3 diffuse{0.9};
    glm::dvec3 specular{1.0};
    double power = 48.0;
    double smoothness = 0.3;
    double anisotropy = 0.0;
    double metallic = 0.0;
    double clearcoat = 0.0;
    double clearcoatPower = 256.0;
};

inline double blinnPhong(glm::dvec3 N, glm::dvec3 L, glm::dvec3 V, double s) {
    const glm::dvec3 H = glm::normalize(L + V);
    return std::pow(std::max(glm::dot(N, H), 0.0), s);
}

inline double heidrichSeidel(glm::dvec3 N, glm::dvec3 D, glm::dvec3 L, glm::dvec3 V, double s) {
    const glm::dvec3 T = glm::normalize(D - glm::dot(D, N) * N);
    const glm::dvec3 P = glm::normalize(L - glm::dot(L, T) * T);
    const glm::dvec3 R = glm::normalize(-L + 2.0 * glm::dot(L, P) * P);
    return std::pow(std::max(glm::dot(V, R), 0.0), s);
}

inline glm::dvec3 shade(const ReferenceMaterial& m, glm::dvec3 N, glm::dvec3 T, glm::dvec3 V, glm::dvec3 L) {
    const double NdotL = std::max(glm::dot(N, L), 0.0);
    if (NdotL <= 0.0) return glm::dvec3(0.0);
    const double lobe = (1.0 - m.anisotropy) * blinnPhong(N, L, V, m.power) + m.anisotropy * heidrichSeidel(N, T, L, V, m.power);
    const glm::dvec3 diffuse = m.diffuse * (1.0 - m.metallic) * NdotL;
    const glm::dvec3 specularColor = m.specular * (1.0 - m.metallic) + m.diffuse * m.metallic;
    const glm::dvec3 specular = specularColor * m.smoothness * lobe;
    const double fresnel = 0.04 + 0.96 * std::pow(1.0 - std::max(glm::dot(N, V), 0.0), 5.0);
    const double coat = m.clearcoat * fresnel;
    return (diffuse + specular) * (1.0 - coat) + glm::dvec3(coat * blinnPhong(N, L, V, m.clearcoatPower));
}

// Point light falloff: 1 / (c + l d + q d^2) times a smooth window that ends at the range.
inline double pointFalloff(glm::dvec3 attenuation, double range, double d) {
    double f = 1.0 / std::max(attenuation.x + attenuation.y * d + attenuation.z * d * d, 1e-5);
    const double window = std::clamp(1.0 - std::pow(d / range, 4.0), 0.0, 1.0);
    return f * window * window;
}

}  // namespace tessera::testing
