#include <algorithm>
#include <array>
#include <cmath>

#include "tessera/gen_assets/noise.hpp"
#include "tessera/gen_assets/textures.hpp"

namespace tessera::gen_assets {

namespace {

using Colour = std::array<float, 3>;

constexpr std::uint32_t kIslandSeed = 0x15A1Du;

Colour mixColour(const Colour& a, const Colour& b, float t) {
    return {mix(a[0], b[0], t), mix(a[1], b[1], t), mix(a[2], b[2], t)};
}

float islandElevation(float u, float v) {
    const float cx = u - 0.5f;
    const float cy = v - 0.5f;
    const float distance = std::sqrt(cx * cx + cy * cy) / 0.5f;  // 1 at the middle of each edge
    // A noisy distance gives the coast bays and headlands instead of a circle.
    const float coastal = distance * (1.0f + 0.4f * fractalNoise(u, v, {3, 3}, 4, kIslandSeed + 1));
    float mask = 1.0f - smoothStep(0.3f, 1.05f, coastal);
    // The undistorted fade guarantees the border is open sea whatever the noise does.
    mask *= 1.0f - smoothStep(0.85f, 0.98f, distance);
    const float hills = fractalNoise(u, v, {4, 4}, 6, kIslandSeed);
    const float ridge = 1.0f - std::fabs(fractalNoise(u, v, {3, 3}, 5, kIslandSeed + 2));
    // At mask 0 the elevation stays below -0.25 (sea floor); at mask 1 above +0.16 (land). The ridged term
    // grows with mask^3 so mountains rise only in the interior and the coast stays low and green.
    const float peaks = std::pow(ridge, 6.0f);  // only the crests of the ridged noise become mountains
    return -0.30f + 0.45f * mask + 0.14f * hills * (0.35f + 0.65f * mask) + 0.45f * mask * mask * mask * peaks;
}

}  // namespace

asset::ImageData generateIslandHeight(int size) {
    asset::ImageData image = asset::ImageData::allocate(size, size, 1, asset::PixelType::U16);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(size);
            const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(size);
            image.setSample(x, y, 0, 0.5f + 0.5f * islandElevation(u, v));
        }
    return image;
}

asset::ImageData generateIslandColor(const asset::ImageData& height) {
    const int size = height.width;
    asset::ImageData image = asset::ImageData::allocate(size, height.height, 3, asset::PixelType::U8);
    const Colour deep = {0.30f, 0.27f, 0.20f};
    const Colour wetSand = {0.64f, 0.56f, 0.40f};
    const Colour sand = {0.86f, 0.78f, 0.56f};
    const Colour lushGrass = {0.30f, 0.50f, 0.17f};
    const Colour dryGrass = {0.42f, 0.48f, 0.20f};
    const Colour rock = {0.45f, 0.41f, 0.36f};
    const Colour peak = {0.64f, 0.61f, 0.57f};
    const auto at = [&](int x, int y) {
        return height.sample(std::clamp(x, 0, size - 1), std::clamp(y, 0, height.height - 1), 0);
    };
    for (int y = 0; y < height.height; ++y)
        for (int x = 0; x < size; ++x) {
            const float h = at(x, y);
            const float dx = at(x + 1, y) - at(x - 1, y);
            const float dy = at(x, y + 1) - at(x, y - 1);
            // Height change per texel, scaled so the steepest few percent of the island reach 1 at any size.
            const float slope = std::sqrt(dx * dx + dy * dy) * 0.5f * static_cast<float>(size) * 0.12f;
            const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(size);
            const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(height.height);
            const float patch = 0.5f + 0.5f * fractalNoise(u, v, {8, 8}, 3, kIslandSeed + 10);
            const float grain = fractalNoise(u, v, {64, 64}, 2, kIslandSeed + 11);

            Colour c = mixColour(deep, wetSand, smoothStep(0.30f, 0.49f, h));
            c = mixColour(c, sand, smoothStep(0.49f, 0.505f, h));
            c = mixColour(c, mixColour(lushGrass, dryGrass, patch), smoothStep(0.515f, 0.55f, h));
            const float rocky = std::max(smoothStep(0.70f, 0.78f, h), smoothStep(0.45f, 0.8f, slope) * smoothStep(0.52f, 0.56f, h));
            c = mixColour(c, rock, rocky);
            c = mixColour(c, peak, smoothStep(0.80f, 0.88f, h));
            for (int channel = 0; channel < 3; ++channel)
                image.setSample(x, y, channel, c[static_cast<std::size_t>(channel)] * (1.0f + 0.06f * grain));
        }
    return image;
}

SurfaceTextures generateTerrainDetail(int size) {
    SurfaceTextures out;
    out.color = asset::ImageData::allocate(size, size, 3, asset::PixelType::U8);
    std::vector<float> rockHeight(static_cast<std::size_t>(size * size));
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(size);
            const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(size);
            // Grass: clumps and blades (fine noise over broad patches).
            const float grass = 0.5f + 0.22f * fractalNoise(u, v, {16, 16}, 3, kIslandSeed + 20) + 0.16f * fractalNoise(u, v, {64, 64}, 2, kIslandSeed + 21);
            // Rock: ridged noise gives cracks between faces.
            const float ridged = 1.0f - std::fabs(fractalNoise(u, v, {6, 6}, 5, kIslandSeed + 22));
            const float cracks = std::pow(ridged, 3.0f);
            const float rock = 0.30f + 0.45f * cracks + 0.10f * fractalNoise(u, v, {32, 32}, 2, kIslandSeed + 23);
            rockHeight[static_cast<std::size_t>(y * size + x)] = 0.6f * cracks + 0.08f * fractalNoise(u, v, {32, 32}, 2, kIslandSeed + 23);
            // Sand: wind ripples bent by noise, and grain.
            const float warp = 0.6f * fractalNoise(u, v, {4, 4}, 2, kIslandSeed + 24);
            const float ripples = std::sin((v * 24.0f + warp) * 6.28318530718f);
            const float sand = 0.5f + 0.10f * ripples + 0.12f * fractalNoise(u, v, {64, 64}, 2, kIslandSeed + 25);
            out.color.setSample(x, y, 0, std::clamp(grass, 0.0f, 1.0f));
            out.color.setSample(x, y, 1, std::clamp(rock, 0.0f, 1.0f));
            out.color.setSample(x, y, 2, std::clamp(sand, 0.0f, 1.0f));
        }
    out.normal = normalMapFromHeight(rockHeight, size, 4.0f);
    return out;
}

}  // namespace tessera::gen_assets
