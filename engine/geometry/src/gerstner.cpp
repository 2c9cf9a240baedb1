#include "tessera/geometry/gerstner.hpp"

#include <cmath>

namespace tessera::geometry {

namespace {
constexpr double kTau = 6.28318530717958647692;

struct Terms {
    glm::dvec2 d;
    double a, w, q, phi;
};

Terms terms(const GerstnerWave& wave) {
    const glm::dvec2 d = glm::normalize(glm::dvec2(wave.direction));
    const double w = kTau / wave.wavelength;
    return {d, wave.amplitude, w, wave.steepness, wave.speed * w};
}
}  // namespace

glm::dvec3 gerstnerPosition(const std::vector<GerstnerWave>& waves, glm::dvec2 xz, double t) {
    glm::dvec3 p(xz.x, 0.0, xz.y);
    for (const GerstnerWave& wave : waves) {
        const Terms k = terms(wave);
        const double theta = k.w * glm::dot(k.d, xz) + k.phi * t;
        p.x += k.q * k.a * k.d.x * std::cos(theta);
        p.z += k.q * k.a * k.d.y * std::cos(theta);
        p.y += k.a * std::sin(theta);
    }
    return p;
}

glm::dvec3 gerstnerNormal(const std::vector<GerstnerWave>& waves, glm::dvec2 xz, double t) {
    glm::dvec3 dx(1, 0, 0), dz(0, 0, 1);
    for (const GerstnerWave& wave : waves) {
        const Terms k = terms(wave);
        const double theta = k.w * glm::dot(k.d, xz) + k.phi * t;
        const double s = std::sin(theta), c = std::cos(theta);
        dx += glm::dvec3(-k.q * k.a * k.d.x * k.w * k.d.x * s, k.a * k.w * k.d.x * c, -k.q * k.a * k.d.y * k.w * k.d.x * s);
        dz += glm::dvec3(-k.q * k.a * k.d.x * k.w * k.d.y * s, k.a * k.w * k.d.y * c, -k.q * k.a * k.d.y * k.w * k.d.y * s);
    }
    return glm::normalize(glm::cross(dz, dx));
}

glm::dvec3 gerstnerSeedNormal(const std::vector<GerstnerWave>& waves, glm::dvec3 p, double t) {
    glm::dvec3 n(0, 1, 0);
    for (const GerstnerWave& wave : waves) {
        const Terms k = terms(wave);
        const double theta = k.w * glm::dot(k.d, glm::dvec2(p.x, p.z)) + k.phi * t;
        const double wa = k.w * k.a;
        n.x -= k.d.x * wa * std::cos(theta);
        n.z -= k.d.y * wa * std::cos(theta);
        n.y -= k.q * wa * std::sin(theta);
    }
    return glm::normalize(n);
}

std::vector<GerstnerWave> gerstnerWaves(const std::vector<float>& waves, const std::vector<float>& shapes, int count) {
    std::vector<GerstnerWave> out;
    for (int i = 0; i < count && static_cast<std::size_t>(i * 4 + 3) < waves.size() && static_cast<std::size_t>(i * 4 + 1) < shapes.size(); ++i) {
        const auto b = static_cast<std::size_t>(i * 4);
        // Off, as tessera_waveIsOn says on the GPU: no direction, or no wavelength (zeros past the waves given).
        if (!(waves[b + 3] > 0.0f) || (waves[b] == 0.0f && waves[b + 1] == 0.0f)) continue;
        out.push_back({{waves[b], waves[b + 1]}, waves[b + 2], waves[b + 3], shapes[b], shapes[b + 1]});
    }
    return out;
}

}  // namespace tessera::geometry
