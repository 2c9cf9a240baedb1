// Morph targets of texture coordinates and vertex colours through the renderer (data/models/morph_uv_color.gltf):
// the unlit panel's pixels against texel(u + weight0 x 0.25) x (white + weight1 x (-0.5, 0, -0.25)), the weights
// sampled by the spec's formulas (tests/common/gltf_spec.hpp), the texel found from the camera in the test.
#include <cmath>
#include <filesystem>
#include <fstream>

#include "gl_fixture.hpp"
#include "gltf_spec.hpp"
#include "grey_panel.hpp"

namespace tessera::testing {
namespace {

constexpr int kWidth = kPanelWidth, kHeight = kPanelHeight;
constexpr const char* kModel = "data/models/morph_uv_color.gltf";

class MorphAttributes : public GlTest {};

TEST_F(MorphAttributes, TexcoordAndColorTargetsMoveTheTextureAndTheColour) {
    const test::GltfSpec spec(kModel);
    const std::string scene = greyPanelScene("tessera_morph_attributes", kModel);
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
        const auto [checked, worst] = checkGreyPanelRow(pixels, 0.25 * w[0], colour);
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
