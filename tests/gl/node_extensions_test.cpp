// EXT_mesh_gpu_instancing and KHR_node_visibility through the renderer (data/models/node_extensions.gltf): which
// pixels show the instanced boxes and the lamp's bulb, against a CPU ray cast of the boxes the file describes (each
// instance's translation, rotation and scale under its node; the lamp's bulb only while the animated visibility
// shows the lamp).
#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <nlohmann/json.hpp>

#include "gl_fixture.hpp"

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kW = 200, kH = 100;
const glm::dvec3 kEye(0.0, 1.0, 10.0), kTarget(0.0, 1.0, 0.0);
constexpr double kFov = 35.0;

// Does the ray from the eye through normalised device point `ndc` meet the unit box placed by `m`?
bool hitsBox(const glm::dmat4& m, const glm::dvec2& ndc) {
    const glm::dmat4 inverse = glm::inverse(glm::perspective(glm::radians(kFov), double(kW) / kH, 0.1, 100.0) * glm::lookAt(kEye, kTarget, {0, 1, 0}));
    const glm::dvec4 a = inverse * glm::dvec4(ndc, -1.0, 1.0), b = inverse * glm::dvec4(ndc, 1.0, 1.0);
    const glm::dmat4 local = glm::inverse(m);
    const glm::dvec3 o = glm::dvec3(local * (a / a.w)), d = glm::dvec3(local * (b / b.w)) - o;
    double near = -1e30, far = 1e30;
    for (int k = 0; k < 3; ++k) {
        if (std::abs(d[k]) < 1e-12) {
            if (std::abs(o[k]) > 0.5) return false;
            continue;
        }
        double t0 = (-0.5 - o[k]) / d[k], t1 = (0.5 - o[k]) / d[k];
        if (t0 > t1) std::swap(t0, t1);
        near = std::max(near, t0), far = std::min(far, t1);
    }
    return near <= far && far > 0.0;
}

glm::dmat4 trs(const glm::dvec3& t, const glm::dquat& r, const glm::dvec3& s) {
    return glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
}

class NodeExtensions : public GlTest {};

TEST_F(NodeExtensions, InstancesAndHiddenNodesDrawAsTheFileSays) {
    const fs::path folder = fs::path(::testing::TempDir()) / "tessera_node_extensions";
    fs::create_directories(folder);
    const std::string scene = (folder / "nodes.scene.yaml").string();
    std::ofstream(scene) << "schema: scene/1\npipeline: tests/data/pipelines/hdr.pipeline.yaml\n"
                         << "camera: {position: [0, 1, 10], target: [0, 1, 0], fov: " << kFov << ", near: 0.1, far: 100}\n"
                         << "ambient: [0, 0, 0]\nenvironment: {color: [0, 0, 0]}\nlights: []\n"
                         << "objects:\n  - name: asset\n    model: data/models/node_extensions.gltf\n";
    // The file's instances (TRANSLATION, ROTATION, SCALE of EXT_mesh_gpu_instancing) and the bulb under the lamp.
    const glm::dquat none(1, 0, 0, 0), turned = glm::angleAxis(glm::radians(45.0), glm::dvec3(0, 1, 0));
    const glm::dmat4 boxes[] = {trs({-3, 0, 0}, none, {1, 1, 1}), trs({-1, 0, 0}, turned, {1, 1, 1}), trs({1, 0, 0}, none, {0.5, 0.5, 0.5}),
                                trs({3, 0, 0}, none, {1, 2, 1})};
    const glm::dmat4 bulb = trs({0, 2, 0}, none, {0.5, 0.5, 0.5});
    for (double t : {0.5, 1.5}) {
        const bool lampShown = t >= 1.0;
        auto lib = freshLibrary();
        auto renderer = render::Renderer::create(*lib, state(), scene, logger());
        ASSERT_TRUE(renderer) << renderer.diagnostics().str();
        (*renderer)->render({kW, kH, static_cast<float>(t)});
        int w = 0, h = 0;
        const std::vector<float> pixels = (*renderer)->frame().readTargetFloat("hdr", w, h);
        ASSERT_EQ(w, kW);
        int compared = 0, red = 0, green = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                // What the ray through the pixel's centre and its four half-pixel neighbours meets: only pixels all
                // five agree on are compared (edges are partly covered).
                int redHits = 0, greenHits = 0;
                for (const glm::dvec2 o : {glm::dvec2(0, 0), glm::dvec2(0.5, 0), glm::dvec2(-0.5, 0), glm::dvec2(0, 0.5), glm::dvec2(0, -0.5)}) {
                    const glm::dvec2 ndc((x + 0.5 + o.x) / kW * 2.0 - 1.0, 1.0 - (y + 0.5 + o.y) / kH * 2.0);
                    bool any = false;
                    for (const glm::dmat4& m : boxes) any = any || hitsBox(m, ndc);
                    redHits += any;
                    greenHits += lampShown && hitsBox(bulb, ndc);
                }
                if ((redHits != 0 && redHits != 5) || (greenHits != 0 && greenHits != 5)) continue;
                const float* p = &pixels[std::size_t((y * kW + x) * 4)];
                ++compared;
                const bool wantRed = redHits == 5, wantGreen = greenHits == 5 && !wantRed;
                red += wantRed;
                green += wantGreen;
                EXPECT_NEAR(p[0], wantRed ? 1.0 : 0.0, 1e-3) << "pixel " << x << "," << y << " at t = " << t;
                EXPECT_NEAR(p[1], wantGreen ? 1.0 : 0.0, 1e-3) << "pixel " << x << "," << y << " at t = " << t;
            }
        EXPECT_GT(compared, kW * kH * 9 / 10);
        EXPECT_GT(red, 600) << "the four instances";
        if (lampShown) {
            EXPECT_GT(green, 20) << "the bulb, once the lamp is shown";
        } else {
            EXPECT_EQ(green, 0);
        }
    }
}

}  // namespace
}  // namespace tessera::testing

namespace tessera::testing {
namespace {

// KHR_materials_variants chosen by the scene's `model: {variant: NAME}`: the box's unlit colour is the mapped
// material's, the default where the variant maps nothing; an unknown name is a positioned error with a suggestion.
TEST_F(NodeExtensions, AModelsVariantIsChosenInTheScene) {
    const fs::path folder = fs::path(::testing::TempDir()) / "tessera_variants";
    fs::create_directories(folder);
    auto scene = [&](const std::string& variant) {
        const std::string path = (folder / "variant.scene.yaml").string();
        std::ofstream(path) << "schema: scene/1\npipeline: tests/data/pipelines/hdr.pipeline.yaml\n"
                            << "camera: {position: [0, 0, 4], target: [0, 0, 0], fov: 40}\nambient: [0, 0, 0]\nenvironment: {color: [0, 0, 0]}\nlights: []\n"
                            << "objects:\n  - name: box\n    model:\n      file: data/models/variants.gltf\n"
                            << (variant.empty() ? std::string() : "      variant: " + variant + "\n");
        return path;
    };
    const std::pair<std::string, glm::vec3> cases[] = {{"", {1, 0, 0}}, {"green", {0, 1, 0}}, {"blue", {0, 0, 1}}, {"'red again'", {1, 0, 0}}};
    for (const auto& [variant, colour] : cases) {
        auto lib = freshLibrary();
        auto renderer = render::Renderer::create(*lib, state(), scene(variant), logger());
        ASSERT_TRUE(renderer) << renderer.diagnostics().str();
        (*renderer)->render({64, 48, 0.0f});
        int w = 0, h = 0;
        const std::vector<float> pixels = (*renderer)->frame().readTargetFloat("hdr", w, h);
        const float* centre = &pixels[std::size_t((24 * w + 32) * 4)];
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre[c], colour[c], 1e-3) << "variant " << variant << " channel " << c;
    }
    auto lib = freshLibrary();
    auto wrong = render::Renderer::create(*lib, state(), scene("bleu"), logger());
    ASSERT_FALSE(wrong);
    EXPECT_TRUE(wrong.diagnostics().contains("variant.scene.yaml:11:16")) << wrong.diagnostics().str();
    EXPECT_TRUE(wrong.diagnostics().contains("has no variant 'bleu' (did you mean 'blue'?)")) << wrong.diagnostics().str();
}

}  // namespace
}  // namespace tessera::testing

namespace tessera::testing {
namespace {

// `model: {file, scene: NAME|INDEX}` places that scene of the file; two placements of two scenes import twice.
TEST_F(NodeExtensions, AModelBlockChoosesTheFilesScene) {
    const fs::path folder = fs::path(::testing::TempDir()) / "tessera_scenes";
    fs::create_directories(folder);
    nlohmann::json doc = nlohmann::json::parse(std::ifstream("data/models/interpolation.gltf"));
    doc["scenes"].push_back({{"name", "one"}, {"nodes", {doc["scenes"][0]["nodes"][0]}}});
    std::ofstream(folder / "scenes.gltf") << doc.dump(1);
    const std::string scene = (folder / "scenes.scene.yaml").string();
    std::ofstream(scene) << "schema: scene/1\npipeline: tests/data/pipelines/hdr.pipeline.yaml\ncamera: {position: [0, 0, 10], target: [0, 0, 0]}\n"
                         << "ambient: [0, 0, 0]\nenvironment: {color: [0, 0, 0]}\nlights: []\nobjects:\n"
                         << "  - name: all\n    model: {file: '" << (folder / "scenes.gltf").string() << "', animation: none}\n"
                         << "  - name: one\n    model: {file: '" << (folder / "scenes.gltf").string() << "', scene: one, animation: none}\n";
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), scene, logger());
    ASSERT_TRUE(renderer) << renderer.diagnostics().str();
    int all = 0, one = 0;
    for (const render::RenderObject& o : (*renderer)->scene().objects()) (o.object == 0 ? all : one) += 1;
    EXPECT_EQ(one, 1);
    EXPECT_EQ(all, 9) << "the file's default scene: nine cubes";
}

}  // namespace
}  // namespace tessera::testing
