#include "tessera/gen_assets/noise.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace tessera::gen_assets {

namespace {

int wrap(int value, int period) {
    const int r = value % period;
    return r < 0 ? r + period : r;
}

// Quintic fade: continuous second derivative, so normal maps built from the noise show no lattice creases.
float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

// Sixteen unit directions written out rather than computed with sin/cos, so the lattice is bit-identical
// whatever the maths library.
constexpr std::array<std::array<float, 2>, 16> kGradients = {{
    {1.0f, 0.0f}, {0.92388f, 0.38268f}, {0.70711f, 0.70711f}, {0.38268f, 0.92388f},
    {0.0f, 1.0f}, {-0.38268f, 0.92388f}, {-0.70711f, 0.70711f}, {-0.92388f, 0.38268f},
    {-1.0f, 0.0f}, {-0.92388f, -0.38268f}, {-0.70711f, -0.70711f}, {-0.38268f, -0.92388f},
    {0.0f, -1.0f}, {0.38268f, -0.92388f}, {0.70711f, -0.70711f}, {0.92388f, -0.38268f},
}};

}  // namespace

std::uint32_t hash2(std::int32_t x, std::int32_t y, std::uint32_t seed) {
    // Two rounds of a multiply-xorshift mixer (the "lowbias32" constants); cheap and free of visible patterns.
    std::uint32_t h = seed ^ (static_cast<std::uint32_t>(x) * 0x9E3779B1u) ^ (static_cast<std::uint32_t>(y) * 0x85EBCA77u);
    for (int round = 0; round < 2; ++round) {
        h ^= h >> 16;
        h *= 0x7FEB352Du;
        h ^= h >> 15;
        h *= 0x846CA68Bu;
        h ^= h >> 16;
    }
    return h;
}

float hashUnit(std::int32_t x, std::int32_t y, std::uint32_t seed) {
    return static_cast<float>(hash2(x, y, seed) >> 8) * (1.0f / 16777216.0f);
}

float valueNoise(float x, float y, Period period, std::uint32_t seed) {
    const float fx = std::floor(x);
    const float fy = std::floor(y);
    const int x0 = wrap(static_cast<int>(fx), period.x);
    const int y0 = wrap(static_cast<int>(fy), period.y);
    const int x1 = wrap(x0 + 1, period.x);
    const int y1 = wrap(y0 + 1, period.y);
    const float tx = fade(x - fx);
    const float ty = fade(y - fy);
    const float top = mix(hashUnit(x0, y0, seed), hashUnit(x1, y0, seed), tx);
    const float bottom = mix(hashUnit(x0, y1, seed), hashUnit(x1, y1, seed), tx);
    return mix(top, bottom, ty);
}

float gradientNoise(float x, float y, Period period, std::uint32_t seed) {
    const float fx = std::floor(x);
    const float fy = std::floor(y);
    const float dx = x - fx;
    const float dy = y - fy;
    const int x0 = wrap(static_cast<int>(fx), period.x);
    const int y0 = wrap(static_cast<int>(fy), period.y);
    const int x1 = wrap(x0 + 1, period.x);
    const int y1 = wrap(y0 + 1, period.y);
    const auto corner = [&](int cx, int cy, float ox, float oy) {
        const auto& g = kGradients[hash2(cx, cy, seed) & 15u];
        return g[0] * ox + g[1] * oy;
    };
    const float tx = fade(dx);
    const float ty = fade(dy);
    const float top = mix(corner(x0, y0, dx, dy), corner(x1, y0, dx - 1.0f, dy), tx);
    const float bottom = mix(corner(x0, y1, dx, dy - 1.0f), corner(x1, y1, dx - 1.0f, dy - 1.0f), tx);
    // 2D gradient noise peaks near +-0.7; scale so the useful range is about [-1, 1].
    return std::clamp(mix(top, bottom, ty) * 1.4f, -1.0f, 1.0f);
}

float fractalNoise(float u, float v, Period basePeriod, int octaves, std::uint32_t seed, float gain) {
    float sum = 0.0f;
    float amplitude = 1.0f;
    float total = 0.0f;
    Period period = basePeriod;
    for (int octave = 0; octave < octaves; ++octave) {
        sum += amplitude * gradientNoise(u * static_cast<float>(period.x), v * static_cast<float>(period.y), period,
                                         seed + static_cast<std::uint32_t>(octave) * 7919u);
        total += amplitude;
        amplitude *= gain;
        period = {period.x * 2, period.y * 2};
    }
    return sum / total;
}

float smoothStep(float edge0, float edge1, float x) {
    const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

float mix(float a, float b, float t) { return a + (b - a) * t; }

}  // namespace tessera::gen_assets
