// KHR_animation_pointer through the renderer (data/models/animation_pointer.gltf): the unlit panel's pixels against
// its base colour factor and texture offset sampled by the spec's formulas (tests/common/gltf_spec.hpp, independent of
// the engine's sampling), the spot light's colour, intensity, cone and position, and the model camera's field of view.
#include <cmath>
#include <filesystem>
#include <fstream>

#include "gl_fixture.hpp"
#include "gltf_spec.hpp"
#include "grey_panel.hpp"

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = kPanelWidth, kHeight = kPanelHeight;
constexpr const char* kModel = "data/models/animation_pointer.gltf";

class AnimationPointer : public GlTest {};

TEST_F(AnimationPointer, MaterialLightAndCameraFollowTheirPointers) {
    const test::GltfSpec spec(kModel);
    const std::string scene = greyPanelScene("tessera_pointer", kModel);
    for (double t : {0.25, 1.25, 1.8}) {
        const std::vector<double> factor = spec.sample(0, 0, t), offset = spec.sample(0, 1, t);
        auto lib = freshLibrary();
        auto renderer = render::Renderer::create(*lib, state(), scene, logger());
        ASSERT_TRUE(renderer) << renderer.diagnostics().str();
        render::Renderer& r = **renderer;
        r.render({kWidth, kHeight, static_cast<float>(t)});
        int w = 0, h = 0;
        const std::vector<float> pixels = r.frame().readTargetFloat("hdr", w, h);
        ASSERT_EQ(w, kWidth);
        // The middle row: where each pixel's ray meets the panel (z = 0), its texel after the animated offset.
        const double colour[3] = {factor[0], factor[1], factor[2]};
        const auto [checked, worst] = checkGreyPanelRow(pixels, offset[0], colour);
        EXPECT_GE(checked, 30) << "t = " << t;  // the panel is about 54 pixels wide
        EXPECT_LT(worst, 4e-3) << "panel pixels against factor x texel at t = " << t;
        // The spot light: colour, intensity (STEP), outer cone (full angle in the scene), its node moved by a pointer.
        const describe::Light* spot = nullptr;
        for (const describe::Light& l : r.scene().desc().lights)
            if (l.name == "asset/spot") spot = &l;
        ASSERT_NE(spot, nullptr);
        const std::vector<double> color = spec.sample(0, 2, t), intensity = spec.sample(0, 3, t), cone = spec.sample(0, 4, t), at = spec.sample(0, 6, t);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(spot->color[c], color[static_cast<std::size_t>(c)], 1e-5) << "t = " << t;
        EXPECT_NEAR(spot->power, intensity[0], 1e-5) << "t = " << t;
        EXPECT_NEAR(spot->outerAngleDegrees, glm::degrees(cone[0]) * 2.0, 1e-3) << "t = " << t;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(spot->position[c], at[static_cast<std::size_t>(c)], 1e-5) << "t = " << t;
        if (t == 1.25) {
            // Back to the rest pose: the file's values again.
            r.scene().setAnimation(0, -1);
            r.render({kWidth, kHeight, static_cast<float>(t)});
            for (const render::RenderObject& o : r.scene().objects()) {
                const std::vector<float>& base = o.material->value("baseColorFactor");
                ASSERT_EQ(base.size(), 4u);
                EXPECT_EQ(base[0], 1.0f);
                EXPECT_EQ(base[1], 0.0f);
                EXPECT_EQ(base[2], 0.0f);
                EXPECT_EQ(o.material->value("baseColorUvTransform").at(0), 0.0f);
            }
            for (const describe::Light& l : r.scene().desc().lights) {
                if (l.name == "asset/spot") {
                    EXPECT_NEAR(l.power, 10.0f, 1e-6);
                }
            }
        }
    }
    // Viewed as a model, through its camera: the field of view follows /cameras/0/perspective/yfov.
    auto lib = freshLibrary();
    auto viewer = render::Renderer::create(*lib, state(), kModel, logger());
    ASSERT_TRUE(viewer) << viewer.diagnostics().str();
    for (double t : {0.5, 1.5}) {
        (*viewer)->render({64, 36, static_cast<float>(t)});
        EXPECT_NEAR((*viewer)->scene().desc().camera.fovDegrees, glm::degrees(spec.sample(0, 5, t)[0]), 1e-3) << "t = " << t;
    }
}

}  // namespace
}  // namespace tessera::testing
