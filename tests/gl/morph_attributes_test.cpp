// Morph targets of texture coordinates and vertex colours through the renderer (data/models/morph_uv_color.gltf):
// the unlit panel's pixels against texel(u + weight0 x 0.25) x (white + weight1 x (-0.5, 0, -0.25)), the weights
// sampled by the spec's formulas (tests/common/gltf_spec.hpp), the texel found from the camera in the test.
#include <cmath>
#include <filesystem>
#include <fstream>

#include "gl_fixture.hpp"
#include "gltf_spec.hpp"

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 160, kHeight = 90;
constexpr const char* kModel = "data/models/morph_uv_color.gltf";

class MorphAttributes : public GlTest {};

double srgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

TEST_F(MorphAttributes, TexcoordAndColorTargetsMoveTheTextureAndTheColour) {
    const test::GltfSpec spec(kModel);
    const fs::path folder = fs::path(::testing::TempDir()) / "tessera_morph_attributes";
    fs::create_directories(folder);
    const std::string scene = (folder / "morph.scene.yaml").string();
    std::ofstream(scene) << "schema: scene/1\npipeline: tests/data/pipelines/hdr.pipeline.yaml\n"
                         << "camera: {position: [0, 0, 4], target: [0, 0, 0], fov: 45, near: 0.1, far: 100}\n"
                         << "ambient: [0, 0, 0]\nenvironment: {color: [0, 0, 0]}\nlights: []\n"
                         << "objects:\n  - name: asset\n    model: " << kModel << "\n";
    const double tanHalf = std::tan(glm::radians(45.0) * 0.5), aspect = static_cast<double>(kWidth) / kHeight;
    const int levels[4] = {0, 255, 128, 64};
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), scene, logger());
    ASSERT_TRUE(renderer) << renderer.diagnostics().str();
    render::Renderer& r = **renderer;
    std::vector<std::vector<float>> middleRows;
    for (double t : {0.0, 0.5, 1.5, 1.9}) {  // (a looping animation is at its start again at 2 s)
        const std::vector<double> w = spec.sample(0, 0, t);
        ASSERT_EQ(w.size(), 2u);
        r.render({kWidth, kHeight, static_cast<float>(t)});
        int width = 0, height = 0;
        const std::vector<float> pixels = r.frame().readTargetFloat("hdr", width, height);
        ASSERT_EQ(width, kWidth);
        const int y = kHeight / 2;
        middleRows.emplace_back(pixels.begin() + static_cast<std::ptrdiff_t>(y) * kWidth * 4, pixels.begin() + static_cast<std::ptrdiff_t>(y + 1) * kWidth * 4);
        const double colour[3] = {1.0 - 0.5 * w[1], 1.0, 1.0 - 0.25 * w[1]};
        int checked = 0;
        double worst = 0.0;
        for (int x = 0; x < kWidth; ++x) {
            const double ndc = 2.0 * (x + 0.5) / kWidth - 1.0;
            const double px = 4.0 * ndc * tanHalf * aspect;
            const double u = (px + 1.0) / 2.0 + 0.25 * w[0];
            const double cell = (u - std::floor(u)) * 4.0;
            const double pixelInCells = (4.0 * tanHalf * aspect * 2.0 / kWidth) * 2.0;
            if (std::abs(px) > 1.0 - 0.05 || std::abs(cell - std::round(cell)) < 1.5 * pixelInCells) continue;  // edges and texel borders
            const double texel = srgbToLinear(levels[static_cast<int>(cell) % 4] / 255.0);
            const float* p = &pixels[(static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x)) * 4];
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(p[c] - colour[c] * texel));
            ++checked;
        }
        EXPECT_GE(checked, 30) << "t = " << t;
        EXPECT_LT(worst, 4e-3) << "panel pixels against the morphed texel and colour at t = " << t << " (weights " << w[0] << ", " << w[1] << ")";
    }
    // Must differ: each weight visibly changes the picture (the texture moves by half a texel, then the colour).
    for (std::size_t k = 1; k < middleRows.size(); ++k) {
        double change = 0.0;
        for (std::size_t i = 0; i < middleRows[k].size(); ++i) change = std::max(change, static_cast<double>(std::abs(middleRows[k][i] - middleRows[k - 1][i])));
        EXPECT_GT(change, 0.1) << "frame " << k << " against frame " << k - 1;
    }
}

}  // namespace
}  // namespace tessera::testing
