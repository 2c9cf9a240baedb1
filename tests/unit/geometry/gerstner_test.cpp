// The exact Gerstner normal equals a numeric derivative of the summed position; the seed's closed form is
// measured against it (and is allowed to be off: that is why Tessera does not use it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tessera/geometry/gerstner.hpp"

namespace tessera::geometry {
namespace {

std::vector<GerstnerWave> makeWaves(int count) {
    std::vector<GerstnerWave> waves;
    for (int i = 0; i < count; ++i) {
        const float angle = 0.7f * static_cast<float>(i) + 0.3f;
        waves.push_back({{std::cos(angle), std::sin(angle)}, 0.35f / (1.0f + 0.5f * static_cast<float>(i)), 14.0f / (1.0f + 0.6f * static_cast<float>(i)),
                         0.3f + 0.3f * static_cast<float>(i % 2), 1.0f + 0.2f * static_cast<float>(i)});
    }
    return waves;
}

glm::dvec3 numericNormal(const std::vector<GerstnerWave>& waves, glm::dvec2 xz, double t) {
    const double h = 1e-5;
    const glm::dvec3 dx = (gerstnerPosition(waves, xz + glm::dvec2(h, 0), t) - gerstnerPosition(waves, xz - glm::dvec2(h, 0), t)) / (2 * h);
    const glm::dvec3 dz = (gerstnerPosition(waves, xz + glm::dvec2(0, h), t) - gerstnerPosition(waves, xz - glm::dvec2(0, h), t)) / (2 * h);
    return glm::normalize(glm::cross(dz, dx));
}

double degreesBetween(glm::dvec3 a, glm::dvec3 b) { return glm::degrees(std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0))); }

struct Errors {
    double exact = 0.0, seed = 0.0;
};

Errors measure(int count) {
    const auto waves = makeWaves(count);
    Errors e;
    for (int i = 0; i < 200; ++i) {
        const glm::dvec2 xz(std::fmod(i * 7.31, 40.0) - 20.0, std::fmod(i * 3.77, 40.0) - 20.0);
        const double t = 0.05 * i;
        const glm::dvec3 truth = numericNormal(waves, xz, t);
        e.exact = std::max(e.exact, degreesBetween(gerstnerNormal(waves, xz, t), truth));
        e.seed = std::max(e.seed, degreesBetween(gerstnerSeedNormal(waves, gerstnerPosition(waves, xz, t), t), truth));
    }
    return e;
}

TEST(Gerstner, ExactNormalEqualsNumericDerivativeForOneWave) {
    const Errors e = measure(1);
    std::printf("1 wave: exact normal max error %.2e deg, seed closed form (at the displaced point) %.2f deg\n", e.exact, e.seed);
    EXPECT_LT(e.exact, 1e-4);
}

TEST(Gerstner, ExactNormalEqualsNumericDerivativeForEightWaves) {
    const Errors e = measure(8);
    std::printf("8 waves: exact normal max error %.2e deg, seed closed form (at the displaced point) %.2f deg\n", e.exact, e.seed);
    EXPECT_LT(e.exact, 1e-4);
    EXPECT_GT(e.seed, 1.0) << "the seed's closed form drops cross terms between waves; it should be measurably off";
}

TEST(Gerstner, FlatWhenThereAreNoWaves) {
    const glm::dvec3 p = gerstnerPosition({}, {3.0, -2.0}, 1.0);
    EXPECT_EQ(p, glm::dvec3(3.0, 0.0, -2.0));
    EXPECT_EQ(gerstnerNormal({}, {3.0, -2.0}, 1.0), glm::dvec3(0, 1, 0));
}

TEST(Gerstner, WavesFromEffectArrays) {
    const std::vector<float> waves = {1, 0, 0.5f, 10, 0, 1, 0.25f, 5};
    const std::vector<float> shapes = {0.5f, 2, 0, 0, 0.3f, 1, 0, 0};
    const auto w = gerstnerWaves(waves, shapes, 2);
    ASSERT_EQ(w.size(), 2u);
    EXPECT_EQ(w[1].amplitude, 0.25f);
    EXPECT_EQ(w[1].wavelength, 5.0f);
    EXPECT_EQ(w[1].steepness, 0.3f);
    EXPECT_EQ(gerstnerWaves(waves, shapes, 1).size(), 1u);
}

}  // namespace
}  // namespace tessera::geometry
