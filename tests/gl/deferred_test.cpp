// Deferred shading (issue #17): objects whose effect has a `gbuffer` variant write their surface into a G-buffer
// (shaders/include/tessera/gbuffer.glsl) and a compute pass lights it (shaders/post/deferred_lighting.comp).
// Checked against a CPU sum of the glTF BRDF over 256 lights on a floor seen at a grazing angle (the hardest case
// for position rebuilt from depth and for the G-buffer's half floats), against the forward pass with shadows,
// environment light and effects that light themselves in front of deferred ones, and for the fallback when the
// target is multisampled.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "floor_scene.hpp"
#include "gl_fixture.hpp"
#include "pbr_reference.hpp"
#include "ray_caster.hpp"
#include "tessera/core/text.hpp"

namespace tessera::testing {
namespace {

constexpr int kWidth = 160, kHeight = 90;

const render::PassCounters* findCounters(const render::Renderer& r, const std::string& pass) {
    for (const render::PassCounters& c : r.frame().counters())
        if (c.pass == pass) return &c;
    return nullptr;
}

struct Difference {
    double worst = 0.0;  // largest channel difference
    int over = 0;        // channels over the tolerance
    std::size_t where = 0;
};

Difference compare(const std::vector<float>& a, const std::vector<float>& b, double absolute, double relative) {
    Difference d;
    EXPECT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
        if (i % 4 == 3) continue;
        const double e = std::abs(double(a[i]) - double(b[i]));
        if (e > d.worst) {
            d.worst = e;
            d.where = i / 4;
        }
        d.over += e > absolute + relative * std::abs(double(b[i])) ? 1 : 0;
    }
    return d;
}

class Deferred : public GlTest {};

TEST_F(Deferred, ManyLightsOnAGrazingPbrFloorMatchACpuSumOfTheBrdf) {
    // 256 point and spot lights over a floor of the uncompensated glTF material (roughness 0.45: highlights that
    // move with the view vector, so a position or normal off by a little shows), seen from 1 m above it.
    const pbr::Material floor{glm::dvec3(0.8), 0.0, 0.45};
    const std::string camera = "{position: [0.0, 1.0, 6.0], target: [0.0, 0.0, -20.0], fov: 60, near: 0.1, far: 100}";
    for (const bool deferred : {false, true}) {
        SCOPED_TRACE(deferred ? "deferred" : "forward");
        const std::string pipeline = deferred ? "tests/data/pipelines/hdr_deferred.pipeline.yaml" : "tests/data/pipelines/hdr.pipeline.yaml";
        const std::string path = writeFloorScene(deferred ? "deferred_floor" : "forward_floor", 256, pipeline, camera, false,
                                                 "tests/data/materials/pbr_floor.material.yaml");
        int gbufferDraws = -1;
        const std::vector<float> hdr = renderTargetFloat(path, "hdr", kWidth, kHeight, [&](render::Renderer& r) {
            r.render({kWidth, kHeight});
            const render::PassCounters* g = findCounters(r, "opaque (G-buffer)");
            gbufferDraws = g ? g->drawn : 0;
        });
        ASSERT_EQ(hdr.size(), std::size_t(kWidth * kHeight * 4));
        EXPECT_EQ(gbufferDraws, deferred ? 1 : 0) << "the floor goes through the G-buffer only in the deferred pipeline";
        auto scene = describe::loadScene(path, roots());
        ASSERT_TRUE(scene.ok()) << scene.diagnostics().str();
        const RayCaster caster(*scene);
        const describe::Camera& cam = scene->camera;
        const glm::dmat4 inverse = glm::inverse(glm::dmat4(cam.projection(float(kWidth) / float(kHeight))) * glm::dmat4(cam.view()));
        const glm::dvec3 eye(cam.position);
        // The CPU answer with 16 of the lights left out: the control the comparison must reject.
        int compared = 0, wrong = 0, controlWrong = 0;
        double worst = 0.0;
        for (int y = 1; y + 1 < kHeight; ++y)
            for (int x = 1; x + 1 < kWidth; ++x) {
                glm::dvec3 origin, direction;
                pixelRay(inverse, x + 0.5, y + 0.5, kWidth, kHeight, origin, direction);
                const auto hit = caster.cast(origin, direction);
                if (!hit) continue;
                // Interior pixels: the rays of the 8 neighbours hit the same face.
                bool interior = true;
                for (int dy = -1; dy <= 1 && interior; ++dy)
                    for (int dx = -1; dx <= 1 && interior; ++dx) {
                        glm::dvec3 o2, d2;
                        pixelRay(inverse, x + dx + 0.5, y + dy + 0.5, kWidth, kHeight, o2, d2);
                        const auto h2 = caster.cast(o2, d2);
                        interior = h2 && h2->surface == hit->surface;
                    }
                if (!interior) continue;
                const glm::dvec3 V = glm::normalize(eye - hit->position);
                glm::dvec3 want(0.0), control(0.0);
                for (std::size_t i = 0; i < scene->lights.size(); ++i) {
                    glm::dvec3 L;
                    const glm::dvec3 radiance = RayCaster::incoming(scene->lights[i], hit->position, L);
                    if (glm::dot(radiance, radiance) <= 0.0) continue;
                    const glm::dvec3 added = radiance * pbr::shade(floor, hit->normal, V, L);
                    want += added;
                    if (i % 16 != 5) control += added;
                }
                ++compared;
                bool bad = false, controlBad = false;
                for (int ch = 0; ch < 3; ++ch) {
                    const double got = hdr[std::size_t((y * kWidth + x) * 4 + ch)];
                    const double tolerance = 2.0 / 255.0 + 0.01 * want[ch];
                    worst = std::max(worst, std::abs(got - want[ch]) / tolerance);
                    bad = bad || std::abs(got - want[ch]) > tolerance;
                    controlBad = controlBad || std::abs(got - control[ch]) > 2.0 / 255.0 + 0.01 * control[ch];
                }
                wrong += bad ? 1 : 0;
                controlWrong += controlBad ? 1 : 0;
            }
        EXPECT_GT(compared, kWidth * kHeight / 3);
        EXPECT_EQ(wrong, 0) << compared << " pixels compared, worst " << worst << " of the tolerance";
        EXPECT_GT(controlWrong, 100) << "16 of 256 lights left out of the CPU sum must show";
        std::printf("%s: %d floor pixels against the CPU sum of 256 lights, worst error %.3f of the tolerance (control: %d wrong)\n",
                    deferred ? "deferred" : "forward", compared, worst, controlWrong);
    }
}

TEST_F(Deferred, WithoutItsLightingPassTheGbufferObjectsStayDark) {
    // The control of the test above: a G-buffer drawn and never lit leaves the quad at its emission (none), so the
    // light in the deferred image is the compute pass's.
    const std::string scene = "tests/data/scenes/pbr_quad.scene.yaml";
    const std::vector<float> lit = renderTargetFloat(scene, "hdr", 64, 36);
    auto text = *readTextFile(scene);
    text.replace(text.find("tests/data/pipelines/hdr.pipeline.yaml"), std::string("tests/data/pipelines/hdr.pipeline.yaml").size(),
                 "tests/data/pipelines/hdr_gbuffer_only.pipeline.yaml");
    const std::string path = (std::filesystem::temp_directory_path() / "tessera_gbuffer_only.scene.yaml").string();
    std::ofstream(path) << text;
    const std::vector<float> dark = renderTargetFloat(path, "hdr", 64, 36, {}, 0.0f, true);
    ASSERT_EQ(lit.size(), dark.size());
    double litMax = 0.0, darkMax = 0.0;
    for (std::size_t i = 0; i < lit.size(); ++i)
        if (i % 4 != 3) {
            litMax = std::max(litMax, double(lit[i]));
            darkMax = std::max(darkMax, double(dark[i]));
        }
    EXPECT_GT(litMax, 0.1);
    EXPECT_EQ(darkMax, 0.0);
}

TEST_F(Deferred, MatchesTheForwardPassWithShadowsEnvironmentAndSelfLitEffects) {
    // The same frame forward and deferred (the forward pipeline's medium preset: one sample, so the G-buffer is
    // used), compared in the float target before post processing.
    const std::string scene = "tests/data/scenes/deferred_mix.scene.yaml";
    int gbufferDrawn = 0, forwardDrawn = 0;
    const auto lit = [&](bool deferred) {
        return [&, deferred](render::Renderer& r) {
            ASSERT_FALSE(r.setQuality("medium").hasErrors());
            r.frame().setSwitch("deferred", deferred);
            if (!deferred) return;
            r.render({kWidth, kHeight});
            const render::PassCounters* g = findCounters(r, "opaque (G-buffer)");
            const render::PassCounters* f = findCounters(r, "opaque");
            gbufferDrawn = g ? g->drawn : -1;
            forwardDrawn = f ? f->drawn : -1;
        };
    };
    const std::vector<float> forward = renderTargetFloat(scene, "hdr", kWidth, kHeight, lit(false));
    const std::vector<float> deferred = renderTargetFloat(scene, "hdr", kWidth, kHeight, lit(true), 0.0f, true);
    ASSERT_EQ(forward.size(), std::size_t(kWidth * kHeight * 4));
    EXPECT_EQ(gbufferDrawn, 4) << "the four PBR objects (the clear coat among them) go through the G-buffer";
    EXPECT_EQ(forwardDrawn, 2) << "the terrain and the seed-material column light themselves";
    // Tolerance: the G-buffer's half floats (11 significant bits) and the position rebuilt from 32-bit depth.
    const Difference d = compare(deferred, forward, 1.0 / 255.0, 0.004);
    EXPECT_EQ(d.over, 0) << "worst " << d.worst << " at pixel " << d.where % kWidth << "," << d.where / kWidth;
    std::printf("deferred against forward: worst channel difference %.5f\n", d.worst);
    // The control: the frame with one light dimmed by 5% differs by more than that tolerance.
    const std::vector<float> dimmed = renderTargetFloat(scene, "hdr", kWidth, kHeight, [&](render::Renderer& r) {
        lit(true)(r);
        editLight(r, 5, [&](describe::Light& l) { l.power *= 0.95f; });
    }, 0.0f, true);
    EXPECT_GT(compare(dimmed, forward, 1.0 / 255.0, 0.004).over, 20);
    asset::ImageData image = renderScene(scene, kWidth, kHeight, 0.0f, lit(true), true);
    writeArtifact(image, "deferred_mix");
}

TEST_F(Deferred, AMultisampledFrameIsLitForwardAndTheLightingPassSkipped) {
    // A frame with the G-buffer (one sample), then the `high` preset (4 samples) with the switch still on: the
    // scene pass draws everything forward, the lighting pass does not run on the G-buffer of the earlier frame,
    // and the frame is the one the same sequence gives with the switch off - to one step of the target's half float
    // (1/1024 relative): two renders of this sequence in one process, both forward, differ by one such step at a few
    // pixels here (a 1-ULP difference between runs this test found, not yet explained), which the lighting pass
    // running on the earlier frame's G-buffer would exceed by orders of magnitude.
    const std::string scene = "tests/data/scenes/deferred_mix.scene.yaml";
    bool gbufferFirst = false, gbufferLast = true;
    const auto sequence = [&](bool deferred) {
        return [&, deferred](render::Renderer& r) {
            ASSERT_FALSE(r.setQuality("medium").hasErrors());
            r.frame().setSwitch("deferred", deferred);
            r.render({96, 54});
            if (deferred) gbufferFirst = findCounters(r, "opaque (G-buffer)") != nullptr;
            ASSERT_FALSE(r.setQuality("high").hasErrors());
            r.render({96, 54});
            if (deferred) gbufferLast = findCounters(r, "opaque (G-buffer)") != nullptr;
        };
    };
    const std::vector<float> forward = renderTargetFloat(scene, "hdr", 96, 54, sequence(false));
    const std::vector<float> fallback = renderTargetFloat(scene, "hdr", 96, 54, sequence(true), 0.0f, true);
    EXPECT_TRUE(gbufferFirst);
    EXPECT_FALSE(gbufferLast);
    ASSERT_EQ(forward.size(), fallback.size());
    const Difference d = compare(fallback, forward, 0.0, 1.0 / 1024.0);
    EXPECT_EQ(d.over, 0) << "worst " << d.worst << " at pixel " << d.where % 96 << "," << d.where / 96;
}

}  // namespace
}  // namespace tessera::testing
