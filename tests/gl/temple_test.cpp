// Temple-scene issue tests: the material against its CPU reference, additive RGB spots in and out of
// shadow, eight mixed lights, the temple golden, and broken model files in a scene.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>

#include "gl_fixture.hpp"
#include "material_reference.hpp"
#include "tessera/core/text.hpp"

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;

class Temple : public GlTest {
protected:
    std::vector<float> renderHdr(const std::string& scene, int w, int h, const std::function<void(render::Renderer&)>& tweak = {}) {
        return renderTargetFloat(scene, "hdr", w, h, tweak);
    }
};

struct MaterialCase {
    const char* name;
    ReferenceMaterial m;
};

TEST_F(Temple, MaterialMatchesCpuReference) {
    // Tolerance: 0.5% relative plus 1e-3 absolute per channel (32-bit float target; the GPU evaluates in
    // single precision and interpolates the world position across the quad's two triangles).
    const int w = 96, h = 64;
    const MaterialCase cases[] = {
        {"blinn-phong", {{0.9, 0.9, 0.9}, {1, 1, 1}, 48.0, 0.3, 0.0, 0.0, 0.0, 256.0}},
        {"half anisotropic", {{0.6, 0.3, 0.2}, {1, 0.9, 0.8}, 32.0, 0.8, 0.5, 0.0, 0.0, 256.0}},
        {"heidrich-seidel", {{0.2, 0.4, 0.6}, {1, 1, 1}, 64.0, 1.0, 1.0, 0.0, 0.0, 256.0}},
        {"metal with clear coat", {{0.9, 0.7, 0.3}, {1, 1, 1}, 24.0, 0.6, 0.2, 0.7, 0.8, 300.0}},
    };
    for (const MaterialCase& c : cases) {
        const auto hdr = renderHdr("tests/data/scenes/material_quad.scene.yaml", w, h, [&](render::Renderer& r) {
            effect::Material& m = *r.scene().objects()[0].material;
            ASSERT_TRUE(m.set("diffuseColor", {float(c.m.diffuse.x), float(c.m.diffuse.y), float(c.m.diffuse.z)}));
            ASSERT_TRUE(m.set("specularColor", {float(c.m.specular.x), float(c.m.specular.y), float(c.m.specular.z)}));
            ASSERT_TRUE(m.set("specularPower", {float(c.m.power)}));
            ASSERT_TRUE(m.set("smoothness", {float(c.m.smoothness)}));
            ASSERT_TRUE(m.set("anisotropy", {float(c.m.anisotropy)}));
            ASSERT_TRUE(m.set("metallic", {float(c.m.metallic)}));
            ASSERT_TRUE(m.set("clearcoat", {float(c.m.clearcoat)}));
            ASSERT_TRUE(m.set("clearcoatPower", {float(c.m.clearcoatPower)}));
        });
        ASSERT_EQ(hdr.size(), std::size_t(w * h * 4));
        // The scene: camera at (0,0,3) looking at the origin, fov 60; the quad's front face at z = 0.005.
        const glm::dmat4 vp = glm::perspective(glm::radians(60.0), double(w) / h, 0.1, 500.0) *
                              glm::lookAt(glm::dvec3(0, 0, 3), glm::dvec3(0), glm::dvec3(0, 1, 0));
        const glm::dmat4 inverse = glm::inverse(vp);
        const glm::dvec3 N(0, 0, 1), T(1, 0, 0), eye(0, 0, 3);
        const glm::dvec3 keyL = -glm::normalize(glm::dvec3(-0.3, -0.4, -1.0));
        const glm::dvec3 keyRadiance = glm::dvec3(1.0, 0.9, 0.8) * 1.5;
        const glm::dvec3 fillPos(1.0, 0.5, 1.5), fillRadiance = glm::dvec3(0.6, 0.7, 1.0) * 2.0;
        int compared = 0;
        double worst = 0.0;
        for (int y = 2; y < h; y += 5)
            for (int x = 2; x < w; x += 5) {
                const glm::dvec2 ndc((x + 0.5) / w * 2.0 - 1.0, 1.0 - (y + 0.5) / h * 2.0);
                glm::dvec4 a = inverse * glm::dvec4(ndc, -1.0, 1.0), b = inverse * glm::dvec4(ndc, 1.0, 1.0);
                const glm::dvec3 p0 = glm::dvec3(a) / a.w, p1 = glm::dvec3(b) / b.w;
                const double t = (0.005 - p0.z) / (p1.z - p0.z);
                const glm::dvec3 P = p0 + (p1 - p0) * t;
                if (std::abs(P.x) > 1.9 || std::abs(P.y) > 1.9) continue;
                const glm::dvec3 V = glm::normalize(eye - P);
                glm::dvec3 expected = glm::dvec3(0.05) * c.m.diffuse * (1.0 - 0.5 * c.m.metallic);
                expected += keyRadiance * shade(c.m, N, T, V, keyL);
                const glm::dvec3 toFill = fillPos - P;
                const double d = glm::length(toFill);
                expected += fillRadiance * pointFalloff({1.0, 0.3, 0.2}, 6.0, d) * shade(c.m, N, T, V, toFill / d);
                for (int ch = 0; ch < 3; ++ch) {
                    const double got = hdr[std::size_t((y * w + x) * 4 + ch)];
                    const double want = expected[ch];
                    const double error = std::abs(got - want);
                    worst = std::max(worst, error / (1e-3 + 0.005 * std::abs(want)));
                    EXPECT_NEAR(got, want, 1e-3 + 0.005 * std::abs(want)) << c.name << " pixel " << x << "," << y << " channel " << ch;
                }
                ++compared;
            }
        EXPECT_GT(compared, 100) << c.name;
        std::printf("%s: %d pixels, worst error %.3f of tolerance\n", c.name, compared, worst);
    }
}

TEST_F(Temple, RgbSpotsAddInAndOutOfEachOthersShadows) {
    const int w = 128, h = 96;
    const std::string scene = "tests/data/scenes/rgb_spots.scene.yaml";
    const auto all = renderHdr(scene, w, h);
    std::vector<std::vector<float>> alone;
    for (int light = 0; light < 3; ++light)
        alone.push_back(renderHdr(scene, w, h, [&](render::Renderer& r) {
            for (int other = 0; other < 3; ++other)
                if (other != light) editLight(r, std::size_t(other), [&](describe::Light& l) { l.power = 0.0f; });
        }));
    ASSERT_EQ(all.size(), std::size_t(w * h * 4));
    int shadowedSomewhere = 0, litByAll = 0;
    for (int p = 0; p < w * h; ++p)
        for (int ch = 0; ch < 3; ++ch) {
            const float sum = alone[0][std::size_t(p * 4 + ch)] + alone[1][std::size_t(p * 4 + ch)] + alone[2][std::size_t(p * 4 + ch)];
            ASSERT_NEAR(all[std::size_t(p * 4 + ch)], sum, 1e-4f + 1e-4f * sum) << "pixel " << p << " channel " << ch;
        }
    // The sums are only meaningful if the picture really has pixels in one light's shadow but not the others'.
    for (int p = 0; p < w * h; ++p) {
        const float r = all[std::size_t(p * 4)], g = all[std::size_t(p * 4 + 1)], b = all[std::size_t(p * 4 + 2)];
        if (r > 0.05f && g > 0.05f && b > 0.05f) ++litByAll;
        if ((r < 0.01f) != (g < 0.01f) || (g < 0.01f) != (b < 0.01f)) ++shadowedSomewhere;
    }
    EXPECT_GT(litByAll, 500);
    EXPECT_GT(shadowedSomewhere, 100);
}

TEST_F(Temple, EightMixedLightsRenderWithoutGlErrors) {
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), "tests/data/scenes/eight_lights.scene.yaml", logger());
    ASSERT_TRUE(renderer.ok()) << renderer.diagnostics().str();
    render::FrameSettings frame{160, 90};
    (*renderer)->render(frame);
    EXPECT_EQ((*renderer)->scene().desc().lights.size(), 8u);
    EXPECT_EQ((*renderer)->scene().shadows().slots().size(), 7u);
    const asset::ImageData image = (*renderer)->readOutput();
    writeArtifact(image, "eight_lights");
    // The fixture's TearDown fails the test on any GL error message.
}

TEST_F(Temple, ANinthLightLightsTheScene) {
    // The seed held eight lights and a ninth was a load error; now the ninth (and the thousandth) just lights.
    std::string text = *readTextFile("tests/data/scenes/eight_lights.scene.yaml");
    text.replace(text.find("objects:"), 8, "  - {name: ninth, type: point, position: [0, 1.5, 0], range: 6, power: 4}\nobjects:");
    const fs::path path = fs::temp_directory_path() / "tessera_nine_lights.scene.yaml";
    std::ofstream(path) << text;
    const asset::ImageData nine = renderScene(path.string(), 160, 90);
    const asset::ImageData eight = renderScene(path.string(), 160, 90, 0.0f, [](render::Renderer& r) { editLight(r, 8, [&](describe::Light& l) { l.power = 0.0f; }); }, true);
    ASSERT_EQ(nine.bytes.size(), eight.bytes.size());
    int brighter = 0;
    for (std::size_t i = 0; i < nine.bytes.size(); ++i) brighter += nine.bytes[i] > eight.bytes[i] + 8 ? 1 : 0;
    EXPECT_GT(brighter, 200);
}

TEST_F(Temple, TempleMatchesGolden) {
    // The scene itself: bloom and depth of field have their own golden (post_test.cpp).
    const asset::ImageData image = renderScene("data/scenes/temple.scene.yaml", 320, 180, 0.0f, [](render::Renderer& r) {
        r.frame().setSwitch("bloom", false);
        r.frame().setSwitch("dof", false);
    });
    writeArtifact(image, "temple");
    expectMatchesGolden(image, "temple");
    // Control: the lamp 15 cm lower (its light and shadows under the roof move; 10 cm moved 0.095% of the pixels
    // once MSAA smoothed the shadow edges, just under the 0.1% the golden allows).
    expectRejectedByGolden(renderScene("data/scenes/temple.scene.yaml", 320, 180, 0.0f,
                                       [](render::Renderer& r) {
                                           r.frame().setSwitch("bloom", false);
                                           r.frame().setSwitch("dof", false);
                                           editLight(r, 1, [&](describe::Light& l) { l.position.y -= 0.15f; });
                                       },
                                       true),
                           "temple");
}

TEST_F(Temple, BrokenModelFilesInASceneAreClearErrors) {
    const fs::path dir = fs::temp_directory_path() / "tessera_broken_models";
    fs::create_directories(dir);
    const std::pair<const char*, const char*> cases[] = {
        {"indices.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"},
        {"nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"},
        {"garbage.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [{\"uri\": \"missing.bin\", \"byteLength\": 64}]}"},
        {"empty.fbx", ""},
    };
    for (const auto& [name, contents] : cases) {
        const fs::path model = dir / name;
        std::ofstream(model, std::ios::binary) << contents;
        const fs::path scene = dir / (std::string(name) + ".scene.yaml");
        std::ofstream(scene) << "schema: scene/1\npipeline: data/pipelines/forward.pipeline.yaml\nobjects:\n"
                                "  - {name: broken, mesh: {type: model, file: " << model.string() << "}, material: data/materials/red_plastic.material.yaml}\n";
        auto lib = freshLibrary();
        auto renderer = render::Renderer::create(*lib, state(), scene.string(), logger());
        EXPECT_FALSE(renderer.ok()) << name;
        EXPECT_TRUE(renderer.diagnostics().contains(scene.string() + ":4:26: error: cannot load model '" + model.string() + "': "))
            << name << ": " << renderer.diagnostics().str();
    }
}

}  // namespace
}  // namespace tessera::testing
