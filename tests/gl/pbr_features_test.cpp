// The PBR material's glTF features against answers computed on the CPU: KHR_texture_transform (where each
// pixel's texel comes from), alpha blending (the composite over a known background), and alpha-masked
// shadows (a CPU ray cast through the mask to the sun).
#include <cmath>
#include <cstdio>
#include <fstream>

#include "gl_fixture.hpp"
#include "pixel_rays.hpp"

namespace tessera::testing {
namespace {

class PbrFeatures : public GlTest {
protected:
    std::filesystem::path folder() const {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        const std::filesystem::path f = std::filesystem::path(::testing::TempDir()) / "tessera_pbr_features" / info->name();
        std::filesystem::create_directories(f);
        return f;
    }
    static std::string write(const std::filesystem::path& path, const std::string& text) {
        std::ofstream(path) << text;
        return path.string();
    }
};

// 8x8 texels of seven colours (channels 0 or 1), neighbours always different.
glm::dvec3 texelColour(int column, int row) {
    const int k = (column * 3 + row * 5) % 7 + 1;
    return {double(k & 1), double((k >> 1) & 1), double((k >> 2) & 1)};
}

TEST_F(PbrFeatures, TextureTransformFollowsKhrTextureTransform) {
    const auto dir = folder();
    asset::ImageData texture = asset::ImageData::allocate(8, 8, 3, asset::PixelType::U8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            for (int c = 0; c < 3; ++c) texture.setSample(x, y, c, float(texelColour(x, y)[c]));
    ASSERT_TRUE(asset::writePng((dir / "colours.png").string(), texture));
    // Emissive only (black base, no lights): each pixel is its texel.
    const glm::dvec4 transform(0.25, 0.1, 0.7, 1.3);
    const double rotation = 0.4;
    write(dir / "transformed.material.yaml",
          "schema: material/1\neffect: tests/data/effects/pbr_bilinear.effect.yaml\nparameters:\n  baseColorFactor: [0, 0, 0, 1]\n  metallicFactor: 0\n"
          "  emissiveFactor: [1, 1, 1]\n  useEmissiveTexture: true\n  emissiveTexture: '" + (dir / "colours.png").string() +
              "'\n  emissiveUvTransform: [0.25, 0.1, 0.7, 1.3]\n  emissiveUvRotation: 0.4\n");
    const std::string scene = write(dir / "quad.scene.yaml",
                                    "schema: scene/1\npipeline: tests/data/pipelines/hdr.pipeline.yaml\ncamera: {position: [0, 0, 3], target: [0, 0, 0], fov: 60}\n"
                                    "ambient: [0, 0, 0]\nobjects:\n  - {name: quad, mesh: {type: box, size: [2, 2, 0.01]}, material: '" +
                                        (dir / "transformed.material.yaml").string() + "'}\n");
    const int w = 160, h = 120;
    const auto hdr = renderTargetFloat(scene, "hdr", w, h);
    ASSERT_EQ(hdr.size(), std::size_t(w * h * 4));
    const PixelRays rays({0, 0, 3}, {0, 0, 0}, 60.0, w, h);
    // What the extension's formula samples for a point of the quad: the transform in glTF's uv space (v down),
    // then GL's bilinear filter with repeat (texel centres at half-integers; GL's rows count from the bottom,
    // which is the image's last row).
    auto expected = [&](const glm::dvec3& P, double angle) {
        const glm::dvec2 uv(P.x + 1.0, P.y + 1.0);  // the box's +Z face: uv in metres from its corner
        glm::dvec2 g(uv.x, 1.0 - uv.y);
        g *= glm::dvec2(transform.z, transform.w);
        // The rotation's direction as Khronos' TextureTransformTest sample asset defines it (its green marker).
        g = glm::dvec2(std::cos(angle) * g.x + std::sin(angle) * g.y, -std::sin(angle) * g.x + std::cos(angle) * g.y) + glm::dvec2(transform.x, transform.y);
        const glm::dvec2 st = glm::dvec2(g.x, 1.0 - g.y) * 8.0 - 0.5;
        const glm::dvec2 base = glm::floor(st), f = st - base;
        auto texel = [](int i, int j) { return texelColour(((i % 8) + 8) % 8, 7 - ((j % 8) + 8) % 8); };
        const int i = int(base.x), j = int(base.y);
        return glm::mix(glm::mix(texel(i, j), texel(i + 1, j), f.x), glm::mix(texel(i, j + 1), texel(i + 1, j + 1), f.x), f.y);
    };
    int compared = 0, wrong = 0, wrongIfReversed = 0;
    double worst = 0.0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::dvec3 P;
            if (!rays.hitPlane(x, y, {0, 0, 1}, 0.005, P) || std::abs(P.x) > 0.95 || std::abs(P.y) > 0.95) continue;
            const glm::dvec3 want = expected(P, rotation), reversed = expected(P, -rotation);
            const glm::dvec3 got(hdr[std::size_t((y * w + x) * 4)], hdr[std::size_t((y * w + x) * 4 + 1)], hdr[std::size_t((y * w + x) * 4 + 2)]);
            ++compared;
            const double error = glm::length(got - want);
            worst = std::max(worst, error);
            if (error > 0.01) ++wrong;
            if (glm::length(got - reversed) > 0.01) ++wrongIfReversed;
        }
    std::printf("texture transform: %d pixels compared, %d wrong (worst %.4f); with the rotation reversed %d would be\n", compared, wrong, worst,
                wrongIfReversed);
    EXPECT_GT(compared, 2000);
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(wrongIfReversed, compared / 3) << "the control (rotation the other way) must not match";
}

TEST_F(PbrFeatures, AlphaBlendCompositesOverTheBackgroundAndMaskDiscards) {
    const auto dir = folder();
    const glm::dvec3 background(0.2, 0.4, 0.6), emissive(1.0, 0.5, 0.25);
    const double alpha = 0.3;
    auto render = [&](const std::string& mode, const std::string& extra, const std::string& queue) {
        const std::string material = write(dir / (mode + ".material.yaml"),
                                           "schema: material/1\neffect: data/effects/pbr.effect.yaml\naxes: {ALPHA_MODE: " + mode + "}\n" + extra +
                                               "parameters: {baseColorFactor: [0, 0, 0, 0.3], metallicFactor: 0, emissiveFactor: [1, 0.5, 0.25], alphaCutoff: 0.5}\n");
        const std::string scene = write(dir / (mode + ".scene.yaml"),
                                        "schema: scene/1\npipeline: tests/data/pipelines/hdr_blend.pipeline.yaml\ncamera: {position: [0, 0, 3], target: [0, 0, 0]}\n"
                                        "ambient: [0, 0, 0]\nobjects:\n  - {name: pane, mesh: {type: box, size: [2, 2, 0.01]}, queue: " + queue +
                                            ", material: '" + material + "'}\n");
        const auto hdr = renderTargetFloat(scene, "hdr", 32, 32);
        return hdr.size() == 32u * 32u * 4u ? glm::dvec3(hdr[(16 * 32 + 16) * 4], hdr[(16 * 32 + 16) * 4 + 1], hdr[(16 * 32 + 16) * 4 + 2]) : glm::dvec3(-1.0);
    };
    // Blend: glTF's alpha over what is behind, C a + B (1 - a); the material's state turns blending on.
    const glm::dvec3 blended = render("blend", "state: {blend: alpha, depth_write: false}\n", "transparent");
    const glm::dvec3 want = emissive * alpha + background * (1.0 - alpha);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(blended[c], want[c], 1e-4) << "blend, channel " << c;
    // Mask: alpha 0.3 is below the cutoff 0.5, so the pane is not there at all.
    const glm::dvec3 masked = render("mask", "", "opaque");
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(masked[c], background[c], 1e-6) << "mask, channel " << c;
    // Opaque: alpha is ignored.
    const glm::dvec3 opaque = render("opaque", "", "opaque");
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(opaque[c], emissive[c], 1e-4) << "opaque, channel " << c;
    std::printf("alpha modes: blend %.4f %.4f %.4f (want %.4f %.4f %.4f), mask shows the background, opaque the pane\n", blended.x, blended.y, blended.z, want.x,
                want.y, want.z);
}

// 4x4 alpha checker: opaque where column + row is even.
bool maskOpaque(int column, int row) { return (column + row) % 2 == 0; }

TEST_F(PbrFeatures, AMaskedCasterShadowsOnlyThroughItsOpaqueTexels) {
    const auto dir = folder();
    asset::ImageData texture = asset::ImageData::allocate(4, 4, 4, asset::PixelType::U8);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            for (int c = 0; c < 3; ++c) texture.setSample(x, y, c, 1.0f);
            texture.setSample(x, y, 3, maskOpaque(x, y) ? 1.0f : 0.0f);
        }
    ASSERT_TRUE(asset::writePng((dir / "checker.png").string(), texture));
    // A 1 m square 2 m above the floor, its top face up (rotated 90 degrees about X), lit by a sun from +X.
    auto scene = [&](const std::string& mode) {
        const std::string material = write(dir / (mode + ".material.yaml"),
                                           "schema: material/1\neffect: data/effects/pbr.effect.yaml\naxes: {ALPHA_MODE: " + mode +
                                               "}\nparameters: {metallicFactor: 0, useBaseColorTexture: true, baseColorTexture: '" + (dir / "checker.png").string() +
                                               "'}\n");
        return write(dir / (mode + ".scene.yaml"),
                     "schema: scene/1\npipeline: tests/data/pipelines/hdr.pipeline.yaml\ncamera: {position: [-1.5, 5, 2.5], target: [-1.5, 0, 0], fov: 30}\n"
                     "ambient: [0, 0, 0]\nlights:\n  - {name: sun, type: directional, direction: [-0.6, -0.8, 0], color: [1, 1, 1], power: 2,"
                     " shadow: {size: 2048, pcf_radius: 0, depth_bias: 0.002}}\nobjects:\n"
                     "  - {name: floor, mesh: {type: box, size: [8, 0.2, 8]}, material: tests/data/materials/pbr_white.material.yaml, transform: {position: [0, -0.1, 0]}}\n"
                     "  - {name: mask, mesh: {type: box, size: [1, 1, 0.01]}, material: '" + material + "', transform: {position: [0, 2, 0], rotation: [90, 0, 0]}}\n");
    };
    const int w = 160, h = 120;
    const PixelRays rays({-1.5, 5, 2.5}, {-1.5, 0, 0}, 30.0, w, h);
    auto compare = [&](const std::vector<float>& hdr, int& compared, int& shadowed) {
        int wrong = 0;
        compared = shadowed = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                glm::dvec3 P;
                if (!rays.hitPlane(x, y, {0, 1, 0}, 0.0, P)) continue;
                // Towards the sun, (0.6, 0.8, 0): the square's plane at y = 2 is 2.5 units away.
                const glm::dvec3 Q = P + 2.5 * glm::dvec3(0.6, 0.8, 0.0);
                const double u = 0.5 - Q.x, v = 0.5 + Q.z;  // the top face's uv (the box's -Z face, turned up)
                if (u < -0.5 || u > 1.5 || v < -0.5 || v > 1.5) continue;  // near the square only
                const double tu = u * 4.0, tv = v * 4.0;
                const double fu = tu - std::floor(tu), fv = tv - std::floor(tv);
                // Texel and square edges: a shadow edge spreads over a pixel's footprint and the 2x2 comparison filter.
                if (fu < 0.15 || fu > 0.85 || fv < 0.15 || fv > 0.85) continue;
                const bool inside = u > 0.0 && u < 1.0 && v > 0.0 && v < 1.0;
                const bool shadow = inside && maskOpaque(int(tu), 3 - int(tv));
                const double got = hdr[std::size_t((y * w + x) * 4)];
                const bool gotShadow = got < 0.1;  // lit: 2 * 0.8 / pi * (1 - F) ~ 0.49
                ++compared;
                shadowed += shadow;
                if (gotShadow != shadow) ++wrong;
            }
        return wrong;
    };
    int compared = 0, shadowed = 0;
    const int wrong = compare(renderTargetFloat(scene("mask"), "hdr", w, h), compared, shadowed);
    std::printf("masked shadow: %d floor pixels compared (%d in shadow), %d wrong\n", compared, shadowed, wrong);
    EXPECT_GT(compared, 1000);
    EXPECT_GT(shadowed, 200);
    EXPECT_EQ(wrong, 0);
    // Control: the same square opaque shadows its transparent texels too, which the ray cast says are lit.
    int controlCompared = 0, controlShadowed = 0;
    const int controlWrong = compare(renderTargetFloat(scene("opaque"), "hdr", w, h, {}, 0.0f, true), controlCompared, controlShadowed);
    std::printf("control, opaque square: %d of %d pixels disagree with the mask's ray cast\n", controlWrong, controlCompared);
    EXPECT_GT(controlWrong, shadowed / 2);
}

}  // namespace
}  // namespace tessera::testing
