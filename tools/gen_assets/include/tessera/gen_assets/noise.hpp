#pragma once
// Deterministic noise for the asset generators: an integer hash (no std::rand, no time), so the same build
// writes the same bytes on every run. Every function tiles: lattice coordinates wrap at the given period,
// so a texture sampled over one period repeats without seams.
#include <cstdint>

namespace tessera::gen_assets {

// Well-mixed 32 bits from two lattice coordinates and a seed.
[[nodiscard]] std::uint32_t hash2(std::int32_t x, std::int32_t y, std::uint32_t seed);
// The same hash as a float in [0, 1).
[[nodiscard]] float hashUnit(std::int32_t x, std::int32_t y, std::uint32_t seed);

struct Period {
    int x = 1;
    int y = 1;
};

// Value noise in [0, 1]; x and y in lattice units (one cell per unit), wrapping at `period` cells.
[[nodiscard]] float valueNoise(float x, float y, Period period, std::uint32_t seed);
// Gradient (Perlin-style) noise, roughly in [-1, 1], zero at lattice points.
[[nodiscard]] float gradientNoise(float x, float y, Period period, std::uint32_t seed);

// Fractal sum of gradient noise over texture coordinates u, v in [0, 1): octave k has period * 2^k cells,
// amplitude gain^k; normalised by the total amplitude, so still roughly in [-1, 1].
[[nodiscard]] float fractalNoise(float u, float v, Period basePeriod, int octaves, std::uint32_t seed, float gain = 0.5f);

// Hermite smoothstep, as in GLSL.
[[nodiscard]] float smoothStep(float edge0, float edge1, float x);
[[nodiscard]] float mix(float a, float b, float t);

}  // namespace tessera::gen_assets
