// KHR_animation_pointer through the renderer (data/models/animation_pointer.gltf): the unlit panel's pixels against
// its base colour factor and texture offset sampled by the spec's formulas (tests/common/gltf_spec.hpp, independent of
// the engine's sampling), the spot light's colour, intensity, cone and position, and the model camera's field of view.
#include <cmath>
#include <filesystem>
#include <fstream>

#include "gl_fixture.hpp"
#include "gltf_spec.hpp"

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 160, kHeight = 90;
constexpr const char* kModel = "data/models/animation_pointer.gltf";

class AnimationPointer : public GlTest {};

double srgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

TEST_F(AnimationPointer, MaterialLightAndCameraFollowTheirPointers) {
    const test::GltfSpec spec(kModel);
    const fs::path folder = fs::path(::testing::TempDir()) / "tessera_pointer";
    fs::create_directories(folder);
    const std::string scene = (folder / "pointer.scene.yaml").string();
    std::ofstream(scene) << "schema: scene/1\npipeline: tests/data/pipelines/hdr.pipeline.yaml\n"
                         << "camera: {position: [0, 0, 4], target: [0, 0, 0], fov: 45, near: 0.1, far: 100}\n"
                         << "ambient: [0, 0, 0]\nenvironment: {color: [0, 0, 0]}\nlights: []\n"
                         << "objects:\n  - name: asset\n    model: " << kModel << "\n";
    const double tanHalf = std::tan(glm::radians(45.0) * 0.5), aspect = static_cast<double>(kWidth) / kHeight;
    const int levels[4] = {0, 255, 128, 64};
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
        const int y = kHeight / 2;
        int checked = 0;
        double worst = 0.0;
        for (int x = 0; x < kWidth; ++x) {
            const double ndc = 2.0 * (x + 0.5) / kWidth - 1.0;
            const double px = 4.0 * ndc * tanHalf * aspect;
            const double u = (px + 1.0) / 2.0 + offset[0];
            const double cell = (u - std::floor(u)) * 4.0;
            const double pixelInCells = (4.0 * tanHalf * aspect * 2.0 / kWidth) * 2.0;  // one pixel (metres) in texels (2 m: 4)
            if (std::abs(px) > 1.0 - 0.05 || std::abs(cell - std::round(cell)) < 1.5 * pixelInCells) continue;  // edges and texel borders
            const double texel = srgbToLinear(levels[static_cast<int>(cell) % 4] / 255.0);
            const float* p = &pixels[(static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x)) * 4];
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(p[c] - factor[static_cast<std::size_t>(c)] * texel));
            ++checked;
        }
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
