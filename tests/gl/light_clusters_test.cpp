// Clustered lighting (issue #17, engine/render light_clusters.hpp): the clustered and reference (the seed's
// loop) paths against each other and against a CPU sum of the documented light formula (ray_caster.hpp), in
// the hard case - a floor seen at a grazing angle, so clusters are long thin slices and hundreds of lights of
// random colour, range and kind (point, spot) cross their borders; the camera moved across cluster borders;
// overflow reported; the shadow budget handed out in its documented order.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "floor_scene.hpp"
#include "gl_fixture.hpp"
#include "ray_caster.hpp"
#include "tessera/core/text.hpp"

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;

const glm::dvec3 kAlbedo{0.8};  // tests/data/materials/matte.material.yaml
constexpr int kWidth = 160, kHeight = 90;

// The HDR pipeline with a `lighting` block.
std::string writeLightingPipeline(const std::string& name, const std::string& lighting) {
    std::string text = *readTextFile("tests/data/pipelines/hdr.pipeline.yaml");
    text += "lighting: " + lighting + "\n";
    const fs::path path = fs::temp_directory_path() / ("tessera_" + name + ".pipeline.yaml");
    std::ofstream(path) << text;
    return path.string();
}

struct Comparison {
    int compared = 0, wrong = 0;
    double worst = 0.0;  // in 1/255
};

class LightClusters : public GlTest {
protected:
    // Renders `scenePath` into its float target with the given method.
    std::vector<float> render(const std::string& scenePath, bool clustered, int width = kWidth, int height = kHeight,
                              const std::function<void(render::Renderer&)>& tweak = {}) {
        return renderTargetFloat(scenePath, "hdr", width, height, [&](render::Renderer& r) {
            r.frame().setClusteredLighting(clustered);
            EXPECT_EQ(r.frame().clusteredLighting(), clustered);
            if (tweak) tweak(r);
        });
    }

    // Every pixel against the CPU's sum over every light (lights.glsl's formula, Lambert), skipping pixels next
    // to the floor's silhouette.
    Comparison compareWithCpu(const std::string& scenePath, const std::vector<float>& hdr, int width, int height) {
        Comparison c;
        auto scene = describe::loadScene(scenePath, roots());
        EXPECT_TRUE(scene.ok()) << scene.diagnostics().str();
        if (!scene || hdr.size() != std::size_t(width * height * 4)) return c;
        const RayCaster caster(*scene);
        EXPECT_TRUE(caster.ok());
        const std::vector<ReferencePixel> ref = referenceImageUnshadowed(caster, *scene, width, height);
        for (int y = 1; y + 1 < height; ++y)
            for (int x = 1; x + 1 < width; ++x) {
                const ReferencePixel& p = ref[std::size_t(y * width + x)];
                bool interior = p.surface >= 0;
                for (int dy = -1; dy <= 1 && interior; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) interior = interior && ref[std::size_t((y + dy) * width + x + dx)].surface == p.surface;
                if (!interior) continue;
                ++c.compared;
                bool bad = false;
                for (int ch = 0; ch < 3; ++ch) {
                    const double got = hdr[std::size_t((y * width + x) * 4 + ch)];
                    const double error = std::abs(got - p.color[ch]);
                    c.worst = std::max(c.worst, error * 255.0);
                    bad = bad || error > 2.0 / 255.0 + 1e-3 * p.color[ch];
                }
                c.wrong += bad ? 1 : 0;
            }
        return c;
    }

    // The CPU answer without visibility (these scenes cast no shadows), for any number of lights.
    static std::vector<ReferencePixel> referenceImageUnshadowed(const RayCaster& caster, const describe::SceneDesc& scene, int width, int height) {
        const describe::Camera& cam = scene.camera;
        const glm::dmat4 inverse = glm::inverse(glm::dmat4(cam.projection(float(width) / float(height))) * glm::dmat4(cam.view()));
        std::vector<ReferencePixel> out(std::size_t(width * height));
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                glm::dvec3 origin, direction;
                pixelRay(inverse, x + 0.5, y + 0.5, width, height, origin, direction);
                const auto hit = caster.cast(origin, direction);
                if (!hit) continue;
                ReferencePixel& px = out[std::size_t(y * width + x)];
                px.surface = hit->surface;
                px.color = glm::dvec3(scene.ambient) * kAlbedo;
                for (const describe::Light& light : scene.lights) {
                    glm::dvec3 L;
                    const glm::dvec3 radiance = RayCaster::incoming(light, hit->position, L);
                    px.color += radiance * kAlbedo * std::max(glm::dot(hit->normal, L), 0.0);
                }
            }
        return out;
    }

    static double maxDifference(const std::vector<float>& a, const std::vector<float>& b) {
        EXPECT_EQ(a.size(), b.size());
        double worst = 0.0;
        for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) worst = std::max(worst, double(std::abs(a[i] - b[i])));
        return worst;
    }
};

TEST_F(LightClusters, EightLightsMatchTheReferenceLoop) {
    // The seed-style scene of eight mixed lights with shadows: both methods, the same frame within 1/255.
    const std::string scene = "tests/data/scenes/eight_lights.scene.yaml";
    const asset::ImageData clustered = renderScene(scene, 160, 90, 0.0f, [](render::Renderer& r) { r.frame().setClusteredLighting(true); });
    const asset::ImageData reference = renderScene(scene, 160, 90, 0.0f, [](render::Renderer& r) { r.frame().setClusteredLighting(false); }, true);
    ASSERT_EQ(clustered.bytes.size(), reference.bytes.size());
    int worst = 0, differing = 0;
    for (std::size_t i = 0; i < clustered.bytes.size(); ++i) {
        const int d = std::abs(int(clustered.bytes[i]) - int(reference.bytes[i]));
        worst = std::max(worst, d);
        differing += d > 0 ? 1 : 0;
    }
    EXPECT_LE(worst, 1) << differing << " channels differ";
    writeArtifact(clustered, "lights_eight_clustered");
}

TEST_F(LightClusters, TwoHundredFiftySixLightsMatchACpuSum) {
    const std::string scene = writeFloorScene("lights256", 256);
    for (const bool clustered : {true, false}) {
        const std::vector<float> hdr = render(scene, clustered);
        const Comparison c = compareWithCpu(scene, hdr, kWidth, kHeight);
        EXPECT_GT(c.compared, kWidth * kHeight / 3);
        EXPECT_EQ(c.wrong, 0) << (clustered ? "clustered: " : "reference: ") << c.compared << " pixels compared, worst " << c.worst << "/255";
        if (clustered) {
            asset::ImageData image;
            image.width = kWidth;
            image.height = kHeight;
            image.channels = 4;
            image.bytes.resize(hdr.size());
            for (std::size_t i = 0; i < hdr.size(); ++i)
                image.bytes[i] = static_cast<std::uint8_t>(std::clamp(i % 4 == 3 ? 1.0f : std::pow(hdr[i] * 0.6f, 1.0f / 2.2f), 0.0f, 1.0f) * 255.0f + 0.5f);
            writeArtifact(image, "lights_256_clustered");
        }
    }
    // Control: one light's range a little shorter must be found by the same comparison.
    const std::vector<float> perturbed = render(scene, true, kWidth, kHeight, [](render::Renderer& r) {
        for (std::size_t i = 1; i < r.scene().desc().lights.size(); i += 8) editLight(r, i, [&](describe::Light& l) { l.range *= 0.8f; });
    });
    EXPECT_GT(compareWithCpu(scene, perturbed, kWidth, kHeight).wrong, 20);
}

TEST_F(LightClusters, NoSeamsWhereTheCameraCrossesClusterBorders) {
    // The camera slides sideways by fractions of a tile and forward by fractions of a depth slice: at every
    // step the clustered frame equals the reference loop's (a light missing from one cluster would show as a
    // tile-shaped seam).
    const std::string scene = writeFloorScene("lights_seams", 128);
    double worst = 0.0;
    for (int step = 0; step < 4; ++step) {
        auto move = [step](render::Renderer& r) {
            editCamera(r, [&](describe::Camera& c) { c.position += glm::vec3(0.13f * float(step), 0.0f, -0.37f * float(step)); });
            editCamera(r, [&](describe::Camera& c) { c.target += glm::vec3(0.13f * float(step), 0.0f, -0.37f * float(step)); });
        };
        const std::vector<float> clustered = render(scene, true, kWidth, kHeight, move);
        const std::vector<float> reference = render(scene, false, kWidth, kHeight, move);
        worst = std::max(worst, maxDifference(clustered, reference));
    }
    EXPECT_LE(worst * 255.0, 1.0);
}

TEST_F(LightClusters, OverflowIsCountedAndWarnedOnce) {
    const std::string pipeline = writeLightingPipeline("capacity4", "{method: clustered, clusters: [8, 4, 8], cluster_capacity: 4}");
    const std::string scene = writeFloorScene("lights_overflow", 256, pipeline);
    std::vector<std::string> warnings;
    const Logger capture([&](LogLevel level, std::string_view m) {
        if (level == LogLevel::Warning) warnings.emplace_back(m);
    });
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), scene, capture);
    ASSERT_TRUE(renderer.ok()) << renderer.diagnostics().str();
    render::Renderer& r = **renderer;
    EXPECT_TRUE(r.frame().clusteredLighting());
    EXPECT_EQ(r.frame().lightClusters().grid(), glm::ivec3(8, 4, 8));
    render::FrameSettings frame{kWidth, kHeight};
    for (int i = 0; i < 5; ++i) r.render(frame);
    const render::ClusterStats stats = r.lightReport(true).clusters;
    ASSERT_TRUE(stats.valid);
    EXPECT_EQ(stats.clusters, 8 * 4 * 8);
    EXPECT_EQ(stats.capacity, 4);
    EXPECT_GT(stats.overflowing, 0);
    EXPECT_GT(stats.maxInCluster, 4);
    EXPECT_LE(stats.listed, stats.clusters * 4);
    ASSERT_EQ(std::count_if(warnings.begin(), warnings.end(), [](const std::string& w) { return w.find("light clusters") != std::string::npos; }), 1)
        << "warnings: " << warnings.size();
    // Enough capacity: nothing overflows, and the lists hold every light each cluster is reached by.
    const std::string roomy = writeLightingPipeline("capacity256", "{method: clustered, clusters: [8, 4, 8], cluster_capacity: 256}");
    auto lib2 = freshLibrary();
    auto second = render::Renderer::create(*lib2, state(), writeFloorScene("lights_roomy", 256, roomy), capture);
    ASSERT_TRUE(second.ok()) << second.diagnostics().str();
    (*second)->render(frame);
    const render::ClusterStats fine = (*second)->lightReport(true).clusters;
    ASSERT_TRUE(fine.valid);
    EXPECT_EQ(fine.overflowing, 0);
    EXPECT_EQ(fine.maxInCluster, stats.maxInCluster);
    // And clustering does cull: on average a cluster lists a small part of the 256 lights.
    EXPECT_LT(fine.listed, fine.clusters * 256 / 8) << fine.listed << " indices in " << fine.clusters << " clusters";
    EXPECT_GT(fine.listed, 0);
}

TEST_F(LightClusters, ShadowBudgetGoesToTheLightsThatMatterMost) {
    // 24 shadowed lights, a budget of 5: the chosen are the five in view whose range covers most of it,
    // (range / distance)^2 (computed here from the scene), in the same order frame after frame.
    const std::string pipeline = writeLightingPipeline("budget5", "{shadow_budget: 5}");
    const std::string scene = writeFloorScene("lights_budget", 24, pipeline,
                                              "{position: [0.0, 1.0, 6.0], target: [0.0, 0.0, -20.0], fov: 60, near: 0.1, far: 100}", true);
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), scene, logger());
    ASSERT_TRUE(renderer.ok()) << renderer.diagnostics().str();
    render::Renderer& r = **renderer;
    EXPECT_EQ(r.scene().shadows().budget(), 5);
    render::FrameSettings frame{kWidth, kHeight};
    r.render(frame);
    std::vector<int> chosen = r.scene().shadows().shadowedLights();
    ASSERT_EQ(chosen.size(), 5u);
    // The expected choice, from the documented rule.
    const describe::SceneDesc& s = r.scene().desc();
    const float aspect = float(kWidth) / float(kHeight);
    const glm::mat4 viewProjection = s.camera.projection(aspect) * s.camera.view();
    std::vector<std::pair<float, int>> ranked;
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
        const describe::Light& l = s.lights[i];
        if (l.type == describe::LightType::Directional) continue;
        bool visible = false;  // any point of the range's box inside the view (the box test, done by sampling its corners and centre)
        const asset::Bounds box{l.position - glm::vec3(l.range), l.position + glm::vec3(l.range)};
        visible = render::boundsTouch(viewProjection, box);
        if (!visible) continue;
        const float d = glm::length(l.position - s.camera.position);
        ranked.emplace_back(d <= l.range ? 2.0f - d / l.range : (l.range / d) * (l.range / d), int(i));
    }
    std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<int> expected;
    for (std::size_t k = 0; k < 5 && k < ranked.size(); ++k) expected.push_back(ranked[k].second);
    std::vector<int> sortedChosen = chosen, sortedExpected = expected;
    std::sort(sortedChosen.begin(), sortedChosen.end());
    std::sort(sortedExpected.begin(), sortedExpected.end());
    EXPECT_EQ(sortedChosen, sortedExpected);
    // Stable: the same lights keep the same slots next frame (their cached maps stay).
    r.render(frame);
    EXPECT_EQ(r.scene().shadows().shadowedLights(), chosen);
    // Moving the camera to the far end gives the budget to other lights.
    editCamera(r, [&](describe::Camera& c) { c.position = glm::vec3(0.0f, 1.0f, -44.0f); });
    editCamera(r, [&](describe::Camera& c) { c.target = glm::vec3(0.0f, 0.0f, -70.0f); });
    r.render(frame);
    EXPECT_NE(r.scene().shadows().shadowedLights(), chosen);
}

TEST_F(LightClusters, OnlyChangedLightsAreUploaded) {
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), writeFloorScene("lights_upload", 64), logger());
    ASSERT_TRUE(renderer.ok()) << renderer.diagnostics().str();
    render::Renderer& r = **renderer;
    render::FrameSettings frame{kWidth, kHeight};
    r.render(frame);
    EXPECT_EQ(r.lightReport(false).bytesUploaded, 65 * sizeof(render::LightData));  // the first frame: all of them
    r.render(frame);
    EXPECT_EQ(r.lightReport(false).bytesUploaded, 0u);
    editLight(r, 5, [&](describe::Light& l) { l.position.y += 0.25f; });
    r.render(frame);
    EXPECT_EQ(r.lightReport(false).bytesUploaded, sizeof(render::LightData));
    editLight(r, 3, [&](describe::Light& l) { l.color.x *= 0.5f; });
    editLight(r, 9, [&](describe::Light& l) { l.range *= 0.5f; });
    r.render(frame);
    EXPECT_EQ(r.lightReport(false).bytesUploaded, 7 * sizeof(render::LightData));  // the span from 3 to 9
}

TEST_F(LightClusters, AThousandLightsLoadAndRender) {
    // The scene limit is 4096 lights; 1024 in a scene render with clustered lighting and no GL error.
    const std::string scene = writeFloorScene("lights1024", 1024);
    const std::vector<float> hdr = render(scene, true, 96, 54);
    ASSERT_EQ(hdr.size(), std::size_t(96 * 54 * 4));
    const Comparison c = compareWithCpu(scene, hdr, 96, 54);
    EXPECT_GT(c.compared, 96 * 54 / 3);
    EXPECT_EQ(c.wrong, 0) << "worst " << c.worst << "/255";
}

TEST_F(LightClusters, DepthPrepassGivesTheSameFrame) {
    // The temple (tessellated terrain, alpha-tested and PBR materials) with and without the pipeline's depth
    // pre-pass: the same frame within 1/255, the pre-pass counted as its own pass.
    auto noPost = [](bool prepass) {
        return [prepass](render::Renderer& r) {
            r.frame().setSwitch("bloom", false);
            r.frame().setSwitch("dof", false);
            r.frame().setDepthPrepass(prepass);
        };
    };
    const asset::ImageData plain = renderScene("data/scenes/temple.scene.yaml", 160, 90, 0.0f, noPost(false));
    bool counted = false;
    const asset::ImageData early = renderScene("data/scenes/temple.scene.yaml", 160, 90, 0.0f,
                                               [&](render::Renderer& r) {
                                                   noPost(true)(r);
                                                   r.render(render::FrameSettings{160, 90});
                                                   for (const auto& c : r.frame().counters()) counted = counted || (c.pass.find("depth pre-pass") != std::string::npos && c.drawn > 0);
                                               },
                                               true);
    EXPECT_TRUE(counted);
    ASSERT_EQ(plain.bytes.size(), early.bytes.size());
    int worst = 0, differing = 0;
    std::string where;
    for (std::size_t i = 0; i < plain.bytes.size(); ++i) {
        const int d = std::abs(int(plain.bytes[i]) - int(early.bytes[i]));
        worst = std::max(worst, d);
        if (d > 1 && differing++ < 12) where += " (" + std::to_string(i / 4 % 160) + "," + std::to_string(i / 4 / 160) + ")";
    }
    EXPECT_LE(worst, 1) << differing << " channels differ by more than 1/255, at" << where;
    writeArtifact(early, "temple_depth_prepass");
    writeArtifact(plain, "temple_no_prepass");
}

}  // namespace
}  // namespace tessera::testing
