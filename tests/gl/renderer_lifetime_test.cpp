// Renderers built, drawn and destroyed one after another in one context (issue #33): what bench does for each
// configuration and the game does on every hot reload of a scene or pipeline. Every later renderer must draw the
// first one's frame bit for bit, with the same light report, and log no GL error or undefined behaviour (the
// fixture fails the test on either). On NVIDIA, which gives a deleted GL name to the next object created, a
// state tracker that kept the deleted objects' bindings drew the second renderer with no clustered light and
// an incomplete framebuffer; Mesa never reuses names, so here the fake-GL unit tests
// (tests/unit/gl/state_tracker_test.cpp) and the device check (`bench --check-rebuilds`, device_run.sh
// section `rebuilds`) are what see a stale binding. What this test caught here: the first renderer's
// environment was prefiltered before seamless cube filtering was switched on (by the tracker's first raster
// state), every later one's after, so the temple's sea differed by one half-float step at 1207 values.
#include "floor_scene.hpp"
#include "gl_fixture.hpp"

namespace tessera::testing {
namespace {

constexpr int kWidth = 160, kHeight = 90;
constexpr int kRebuilds = 5;

struct Drawn {
    asset::ImageData image;
    render::LightReport lights;
};

class RendererLifetime : public GlTest {
protected:
    // One renderer of `scene`: two frames (the second is kept), then destroyed.
    Drawn drawOnce(effect::Library& lib, const std::string& scene, const std::function<void(render::Renderer&)>& setup) {
        auto renderer = render::Renderer::create(lib, state(), scene, logger());
        EXPECT_TRUE(renderer.ok()) << renderer.diagnostics().str();
        if (!renderer) return {};
        if (setup) setup(**renderer);
        render::FrameSettings frame{kWidth, kHeight};
        (*renderer)->render(frame);
        frame.time = 1.0f / 60.0f;
        (*renderer)->render(frame);
        return {(*renderer)->readOutput(), (*renderer)->lightReport(true)};
    }

    // The first renderer, then kRebuilds more, each built after the last was destroyed, on one library (as bench
    // and the hot reload keep theirs).
    void expectEveryRebuildDrawsTheFirstFrame(const std::string& scene, const std::string& name,
                                              const std::function<void(render::Renderer&)>& setup = {}) {
        auto lib = freshLibrary();
        const Drawn first = drawOnce(*lib, scene, setup);
        ASSERT_EQ(first.image.bytes.size(), std::size_t(kWidth * kHeight * 4));
        writeArtifact(first.image, "lifetime_" + name);
        if (first.lights.clustered) {
            EXPECT_GT(first.lights.clusters.listed, 0) << first.lights.str();
        }
        for (int i = 1; i <= kRebuilds; ++i) {
            const Drawn again = drawOnce(*lib, scene, setup);
            const tools::CompareResult c = tools::compareImages(first.image, again.image, 0);  // tolerance 0: bit for bit
            EXPECT_TRUE(c.sameSize) << "renderer " << i + 1;
            EXPECT_EQ(c.matchingFraction, 1.0) << "renderer " << i + 1 << " of " << name << " differs from the first: " << c.str();
            EXPECT_EQ(again.lights.str(), first.lights.str()) << "renderer " << i + 1 << " of " << name;
            EXPECT_EQ(again.lights.clusters.listed, first.lights.clusters.listed);
            EXPECT_EQ(again.lights.shadowed, first.lights.shadowed);
            if (!c.passes(1.0)) writeArtifact(again.image, "lifetime_" + name + "_renderer" + std::to_string(i + 1));
        }
    }
};

TEST_F(RendererLifetime, TheTempleDrawsTheSameInEveryLaterRenderer) {
    // The low preset (one sample, no depth of field or AO: the game's on a software renderer) keeps six
    // temples affordable here; its cascades, cube shadows, clusters, water and post passes are all still drawn.
    expectEveryRebuildDrawsTheFirstFrame("data/scenes/temple.scene.yaml", "temple", [](render::Renderer& r) {
        const Diagnostics d = r.setQuality("low");
        EXPECT_FALSE(d.hasErrors()) << d.str();
    });
}

TEST_F(RendererLifetime, PointLightsWithoutASunDrawTheSameInEveryLaterRenderer) {
    // No directional light, so no 2D shadow map: the case whose second renderer logged incomplete-framebuffer
    // errors and an unbound depth sampler on NVIDIA.
    const std::string scene = writeFloorScene("lifetime_points", 8, "tests/data/pipelines/hdr.pipeline.yaml",
                                              "{position: [0.0, 1.0, 6.0], target: [0.0, 0.0, -20.0], fov: 60, near: 0.1, far: 100}", false,
                                              "tests/data/materials/matte.material.yaml", false);
    expectEveryRebuildDrawsTheFirstFrame(scene, "points");
}

TEST_F(RendererLifetime, AThousandLightsDrawTheSameInEveryLaterRenderer) {
    const std::string scene = writeFloorScene("lifetime_lights1024", 1024);
    expectEveryRebuildDrawsTheFirstFrame(scene, "lights1024", [](render::Renderer& r) {
        r.frame().setClusteredLighting(true);
        EXPECT_TRUE(r.frame().clusteredLighting());
    });
}

}  // namespace
}  // namespace tessera::testing
