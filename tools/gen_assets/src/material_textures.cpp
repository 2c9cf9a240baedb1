#include <algorithm>
#include <array>
#include <cmath>

#include "tessera/gen_assets/noise.hpp"
#include "tessera/gen_assets/pastry.hpp"
#include "tessera/gen_assets/textures.hpp"

namespace tessera::gen_assets {

namespace {

using Colour = std::array<float, 3>;
using asset::ImageData;
using asset::PixelType;

constexpr std::uint32_t kBrickSeed = 0xB41Cu;
constexpr std::uint32_t kMetalSeed = 0x3E7Au;
constexpr std::uint32_t kWoodSeed = 0x900Du;
constexpr std::uint32_t kStoneSeed = 0x5701Eu;
constexpr std::uint32_t kPastrySeed = 0xC401Au;

constexpr float kPi = 3.14159265358979f;

Colour mixColour(const Colour& a, const Colour& b, float t) {
    return {mix(a[0], b[0], t), mix(a[1], b[1], t), mix(a[2], b[2], t)};
}

void store(ImageData& image, int x, int y, const Colour& c, float scale = 1.0f) {
    for (int channel = 0; channel < 3; ++channel) image.setSample(x, y, channel, c[static_cast<std::size_t>(channel)] * scale);
}

// Texel centre in texture coordinates.
float centre(int i, int size) { return (static_cast<float>(i) + 0.5f) / static_cast<float>(size); }

// Distance in texels from a point at fraction f of a cell `cellTexels` wide to the nearer cell edge.
float edgeDistance(float f, float cellTexels) { return std::min(f, 1.0f - f) * cellTexels; }

}  // namespace

ImageData normalMapFromHeight(const std::vector<float>& height, int size, float strength) {
    ImageData image = ImageData::allocate(size, size, 3, PixelType::U8);
    // Wrapping neighbours keep the normal map as seamless as the tiling height field.
    const auto at = [&](int x, int y) {
        return height[static_cast<std::size_t>(((y + size) % size) * size + (x + size) % size)];
    };
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float dx = 0.5f * (at(x + 1, y) - at(x - 1, y)) * strength;
            const float dy = 0.5f * (at(x, y - 1) - at(x, y + 1)) * strength;  // along +V, which is up the image
            const float length = std::sqrt(dx * dx + dy * dy + 1.0f);
            store(image, x, y, {0.5f - 0.5f * dx / length, 0.5f - 0.5f * dy / length, 0.5f + 0.5f / length});
        }
    return image;
}

BrickTextures generateBrick(int size) {
    constexpr int kRows = 8;
    constexpr int kBricksPerRow = 4;
    const float texel = static_cast<float>(size) / 256.0f;  // feature sizes are designed at 256 px
    const float mortar = 1.8f * texel;
    const float brickTexels = static_cast<float>(size) / kBricksPerRow;
    const float rowTexels = static_cast<float>(size) / kRows;
    BrickTextures out{ImageData::allocate(size, size, 3, PixelType::U8), {},
                      ImageData::allocate(size, size, 1, PixelType::U8), ImageData::allocate(size, size, 1, PixelType::U8)};
    std::vector<float> height(static_cast<std::size_t>(size) * static_cast<std::size_t>(size));
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float u = centre(x, size);
            const float v = centre(y, size);
            const float rowF = v * kRows;
            const int row = static_cast<int>(rowF);
            const float column = u * kBricksPerRow + ((row & 1) ? 0.5f : 0.0f);  // running bond
            const int brick = static_cast<int>(column) % kBricksPerRow;
            const float toJoint = std::min(edgeDistance(column - std::floor(column), brickTexels),
                                           edgeDistance(rowF - static_cast<float>(row), rowTexels)) +
                                  1.3f * texel * gradientNoise(u * 32.0f, v * 32.0f, {32, 32}, kBrickSeed);  // chipped edges
            const float face = smoothStep(mortar, mortar + 3.0f * texel, toJoint);
            const float surface = fractalNoise(u, v, {16, 16}, 4, kBrickSeed + 1);
            const float tint = hashUnit(brick, row, kBrickSeed + 2);
            const float brickHeight = 0.75f + 0.05f * hashUnit(brick, row, kBrickSeed + 3) + 0.06f * surface;
            height[static_cast<std::size_t>(y * size + x)] = mix(0.12f + 0.04f * surface, brickHeight, face);

            const float burnt = hashUnit(brick, row, kBrickSeed + 4) < 0.15f ? 0.72f : 1.0f;
            const Colour brickColour = mixColour({0.56f, 0.23f, 0.15f}, {0.70f, 0.34f, 0.22f}, tint);
            const Colour mortarColour = {0.62f, 0.60f, 0.56f};
            const float speckle = 0.92f + 0.08f * fractalNoise(u, v, {32, 32}, 2, kBrickSeed + 5);
            store(out.color, x, y, mixColour(mortarColour, {brickColour[0] * burnt, brickColour[1] * burnt, brickColour[2] * burnt}, face),
                  speckle);
            // Joints are recessed, so they see less sky than the faces.
            out.ambientOcclusion.setSample(x, y, 0, mix(0.45f, 1.0f, smoothStep(mortar - 0.5f * texel, mortar + 5.0f * texel, toJoint)) *
                                                        (0.96f + 0.04f * surface));
            out.roughness.setSample(x, y, 0, mix(0.95f, 0.78f + 0.08f * surface, face));
        }
    out.normal = normalMapFromHeight(height, size, 3.0f / texel);
    return out;
}

SurfaceTextures generateMetal(int size) {
    SurfaceTextures out{ImageData::allocate(size, size, 3, PixelType::U8), ImageData::allocate(size, size, 1, PixelType::U8), {}};
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float u = centre(x, size);
            const float v = centre(y, size);
            // Few cells along U and many along V: long thin streaks running along U, as left by brushing.
            const float streak = 0.6f * fractalNoise(u, v, {2, 96}, 3, kMetalSeed) + 0.4f * fractalNoise(u, v, {6, 192}, 2, kMetalSeed + 1);
            const float blotch = fractalNoise(u, v, {3, 3}, 3, kMetalSeed + 2);
            const float grey = 0.60f + 0.06f * streak + 0.03f * blotch;
            store(out.color, x, y, {grey * 0.97f, grey * 0.99f, grey * 1.02f});
            out.roughness.setSample(x, y, 0, 0.32f + 0.10f * streak + 0.05f * blotch);
        }
    return out;
}

SurfaceTextures generateWood(int size) {
    constexpr float kRings = 10.0f;  // an integer, so the rings tile along V
    SurfaceTextures out{ImageData::allocate(size, size, 3, PixelType::U8), ImageData::allocate(size, size, 1, PixelType::U8), {}};
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float u = centre(x, size);
            const float v = centre(y, size);
            const float ringPosition = v * kRings + 0.6f * fractalNoise(u, v, {2, 2}, 3, kWoodSeed) +
                                       0.15f * fractalNoise(u, v, {6, 6}, 2, kWoodSeed + 1);
            const float ring = ringPosition - std::floor(ringPosition);
            // Latewood: a dark band at the end of each year's growth, fading out sharply.
            const float late = smoothStep(0.55f, 0.85f, ring) * (1.0f - smoothStep(0.9f, 1.0f, ring));
            const float grain = fractalNoise(u, v, {4, 128}, 2, kWoodSeed + 2);
            const Colour c = mixColour({0.74f, 0.53f, 0.32f}, {0.47f, 0.29f, 0.15f}, std::clamp(0.85f * late + 0.2f * grain, 0.0f, 1.0f));
            store(out.color, x, y, c);
            out.roughness.setSample(x, y, 0, 0.5f + 0.2f * late + 0.08f * grain);
        }
    return out;
}

SurfaceTextures generateStone(int size) {
    constexpr int kCourses = 4;
    const float texel = static_cast<float>(size) / 256.0f;
    const float joint = 2.0f * texel;
    const float courseTexels = static_cast<float>(size) / kCourses;
    SurfaceTextures out{ImageData::allocate(size, size, 3, PixelType::U8), {}, {}};
    std::vector<float> height(static_cast<std::size_t>(size) * static_cast<std::size_t>(size));
    for (int y = 0; y < size; ++y) {
        const float v = centre(y, size);
        const int course = static_cast<int>(v * kCourses);
        // Two or three blocks of random widths per course; edges[] are cumulative fractions of the width.
        const int blocks = 2 + static_cast<int>(hash2(course, 0, kStoneSeed) % 2u);
        std::array<float, 4> edges{};
        for (int b = 0; b < blocks; ++b) edges[static_cast<std::size_t>(b) + 1] = edges[static_cast<std::size_t>(b)] + 0.6f + 0.8f * hashUnit(course, b, kStoneSeed + 1);
        const float total = edges[static_cast<std::size_t>(blocks)];
        const float offset = hashUnit(course, 7, kStoneSeed + 2);  // so vertical joints do not line up
        for (int x = 0; x < size; ++x) {
            const float u = centre(x, size);
            const float along = (u + offset - std::floor(u + offset)) * total;
            int block = 0;
            while (block + 1 < blocks && along >= edges[static_cast<std::size_t>(block) + 1]) ++block;
            const float left = (along - edges[static_cast<std::size_t>(block)]) / total * static_cast<float>(size);
            const float right = (edges[static_cast<std::size_t>(block) + 1] - along) / total * static_cast<float>(size);
            const float rowF = v * kCourses;
            const float toJoint = std::min({left, right, edgeDistance(rowF - std::floor(rowF), courseTexels)}) +
                                  2.5f * texel * fractalNoise(u, v, {24, 24}, 2, kStoneSeed + 3);
            const float face = smoothStep(joint, joint + 5.0f * texel, toJoint);
            const float rough = fractalNoise(u, v, {6, 6}, 5, kStoneSeed + 4);
            const float blockTint = hashUnit(block, course, kStoneSeed + 5);
            height[static_cast<std::size_t>(y * size + x)] = mix(0.1f, 0.7f + 0.12f * rough + 0.08f * blockTint, face);
            const Colour limestone = mixColour({0.76f, 0.71f, 0.62f}, {0.70f, 0.66f, 0.60f}, blockTint);
            store(out.color, x, y, mixColour({0.50f, 0.47f, 0.42f}, limestone, face), 0.9f + 0.1f * rough);
        }
    }
    out.normal = normalMapFromHeight(height, size, 2.5f / texel);
    return out;
}

ImageData generatePastryColor(int size) {
    ImageData image = ImageData::allocate(size, size, 3, PixelType::U8);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float u = centre(x, size);
            const float v = 1.0f - centre(y, size);  // v = 0 is the bottom row (see the conventions in textures.hpp)
            const float ridge = 0.5f + 0.5f * std::cos(2.0f * kPi * (u * kPastryTwists + v));
            const float top = 0.5f + 0.5f * std::sin(2.0f * kPi * v);  // v = 0.25 is the top of the cross-section
            const float tips = 1.0f - std::sin(kPi * u);                // thin tips bake darker
            const float speckle = fractalNoise(u, v, {16, 16}, 3, kPastrySeed);
            Colour c = mixColour({0.90f, 0.75f, 0.47f}, {0.82f, 0.54f, 0.21f}, std::clamp(0.7f * top + 0.3f * ridge, 0.0f, 1.0f));
            c = mixColour(c, {0.55f, 0.30f, 0.10f}, std::clamp(0.55f * ridge * top + 0.35f * tips, 0.0f, 1.0f));
            store(image, x, y, c, 1.0f + 0.05f * speckle);
        }
    return image;
}

ImageData generateSolid(int size, float red, float green, float blue) {
    ImageData image = ImageData::allocate(size, size, 3, PixelType::U8);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) store(image, x, y, {red, green, blue});
    return image;
}

}  // namespace tessera::gen_assets
