// Temporal anti-aliasing (issue #37) against independent answers: the still view converges to the view rendered 4x
// larger and box-filtered in linear light; an object moving a pixel a frame leaves no trail; a glossy bumpy sphere's
// specular aliasing flickers far less from frame to frame than the jittered frames it is made of.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gl_fixture.hpp"
#include "image_metrics.hpp"

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDisplayPipeline = "tests/data/pipelines/taa_display.pipeline.yaml";

// The display pipeline with its scene drawn with MSAA 4x (and no TAA), where the tests may write.
std::string writeMsaaPipeline() {
    std::ifstream in(kDisplayPipeline);
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    const std::string from = "depth: true, samples: 1";
    s.replace(s.find(from), from.size(), "depth: true, samples: 4");
    const fs::path path = fs::path(::testing::TempDir()) / "taa_msaa.pipeline.yaml";
    std::ofstream(path) << s;
    return path.string();
}

// `scene` with another pipeline, written where the tests may write.
std::string withPipeline(const std::string& scene, const std::string& pipeline, const std::string& name) {
    std::ifstream in(scene);
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    const std::string key = "pipeline: ";
    const std::size_t at = s.find(key);
    s.replace(at + key.size(), s.find('\n', at) - at - key.size(), pipeline);
    const fs::path path = fs::path(::testing::TempDir()) / (name + ".scene.yaml");
    std::ofstream(path) << s;
    return path.string();
}

class TemporalAa : public GlTest {
protected:
    std::unique_ptr<render::Renderer> load(const std::string& scene) {
        auto renderer = render::Renderer::create(library(), state(), scene, logger());
        EXPECT_TRUE(renderer.ok()) << renderer.diagnostics().str();
        return renderer ? std::move(*renderer) : nullptr;
    }
    static std::vector<float> read(render::Renderer& r, const std::string& target, int w, int h) {
        int width = 0, height = 0;
        std::vector<float> pixels = r.frame().readTargetFloat(target, width, height);
        EXPECT_EQ(width, w);
        EXPECT_EQ(height, h);
        return pixels;
    }
    // A PBR material of `parameters` and a scene of the display pipeline (`body`: its camera, lights and objects, where
    // MATERIAL names that material), written where the tests may write; the scene's path.
    static std::string writeScene(const std::string& name, const std::string& parameters, std::string body) {
        const fs::path dir = fs::path(::testing::TempDir()) / ("tessera_taa_" + name);
        fs::create_directories(dir);
        const fs::path material = dir / (name + ".material.yaml");
        std::ofstream(material) << "schema: material/1\neffect: data/effects/pbr.effect.yaml\nparameters: {" << parameters << "}\n";
        for (std::size_t at = body.find("MATERIAL"); at != std::string::npos; at = body.find("MATERIAL")) body.replace(at, 8, "'" + material.string() + "'");
        const fs::path scene = dir / (name + ".scene.yaml");
        std::ofstream(scene) << "schema: scene/1\npipeline: " << kDisplayPipeline << "\n" << body;
        return scene.string();
    }
    // A display image (sRGB-encoded) as a PNG.
    static void save(const std::vector<float>& image, int w, int h, const std::string& name) {
        asset::ImageData out = asset::ImageData::allocate(w, h, 4, asset::PixelType::U8);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < 4; ++c) out.setSample(x, y, c, c == 3 ? 1.0f : float(channel(image, std::size_t(y * w + x), c)));
        writeArtifact(out, name);
    }
};

// The still camera as a player sees it (tone mapped to 8 bits): after two cycles of the jitter (64 frames) the resolve is within
// 32 dB of the view rendered 4x larger without anti-aliasing and box-filtered in linear light, over the pixels where
// that reference has edges, and at least 4 dB better than MSAA 4x; its compute and fragment forms agree.
TEST_F(TemporalAa, AStillViewConvergesToTheSupersampledView) {
    const std::string edges = "tests/data/scenes/aa_edges.scene.yaml";
    const std::string taaScene = withPipeline(edges, kDisplayPipeline, "taa_edges");
    const int w = 160, h = 90, factor = 4;
    auto switchOff = [](render::Renderer& r) { r.frame().setSwitch("taa", false); };
    const std::vector<float> big = renderTargetFloat(taaScene, "resolved", w * factor, h * factor, switchOff);
    ASSERT_EQ(big.size(), std::size_t(w * h * factor * factor * 4));
    const std::vector<float> reference = boxFilterEncoded(big, w, h, factor);
    std::vector<std::size_t> edgePixels, interior;
    splitEdges(reference, w, h, edgePixels, interior);
    ASSERT_GT(edgePixels.size(), 300u);
    const std::vector<float> plain = renderTargetFloat(taaScene, "resolved", w, h, switchOff, 0.0f, true);
    const std::vector<float> msaa = renderTargetFloat(withPipeline(edges, writeMsaaPipeline(), "taa_msaa"), "resolved", w, h, switchOff, 0.0f, true);
    // Fragment and compute forms, and the fragment form sharpened (the test pipeline's sharpness is 0: a box
    // filter is the reference, which any sharpening moves away from; the forward pipeline's 0.1 is printed).
    std::vector<float> resolved[3];
    for (int form = 0; form < 3; ++form) {
        auto r = load(taaScene);
        ASSERT_TRUE(r);
        r->frame().setComputePost(form == 1);
        if (form == 2) {
            ASSERT_TRUE(r->frame().setPostValue("sharpen", "sharpness", {0.1f}));
        }
        for (int frame = 0; frame < 2 * render::kJitterSamples; ++frame) r->render(render::FrameSettings{w, h, 0.0f});
        resolved[form] = read(*r, "resolved", w, h);
        ASSERT_EQ(resolved[form].size(), reference.size());
    }
    save(reference, w, h, "taa/edges_reference");
    save(resolved[0], w, h, "taa/edges_taa");
    save(msaa, w, h, "taa/edges_msaa");
    const double none = psnr(plain, reference, edgePixels), four = psnr(msaa, reference, edgePixels), taa = psnr(resolved[0], reference, edgePixels);
    std::printf("edge PSNR over %zu edge pixels: no AA %.2f dB, MSAA 4x %.2f dB, TAA after %d frames %.2f dB (sharpened 0.1: %.2f dB); interior: TAA %.2f dB\n",
                edgePixels.size(), none, four, 2 * render::kJitterSamples, taa, psnr(resolved[2], reference, edgePixels), psnr(resolved[0], reference, interior));
    EXPECT_GE(taa, 32.0);
    EXPECT_GE(taa - four, 4.0);
    double worst = 0.0;
    for (std::size_t i = 0; i < resolved[0].size(); ++i) worst = std::max(worst, double(std::fabs(resolved[0][i] - resolved[1][i])));
    EXPECT_LE(worst, 1.0 / 255.0 + 1e-6) << "compute and fragment TAA differ by " << worst;
}

// A box moving right by a pixel a frame over a flat backdrop (lit from the camera, so its shadow stays hidden behind
// it): every pixel it uncovered four or more frames ago and not next to it now (a pixel of the edge itself, which the
// jitter moves) shows the backdrop again, within 2/255 of the frame drawn without TAA (the answer: that frame, with
// the box where it is now). The box's edges are tilted 20 degrees, so a pixel it left four frames ago can still be
// 1.5 pixels from the edge, inside the resolve's neighbourhood, where the clamp keeps the box's colour: there the
// motion pass is what tells the resolve that the box moved away. Without it (the control) that band keeps a trail.
TEST_F(TemporalAa, AnObjectMovingAPixelAFrameLeavesNoTrail) {
    const fs::path path = fs::path(::testing::TempDir()) / "taa_moving.scene.yaml";
    std::ofstream(path) << "schema: scene/1\npipeline: " << kDisplayPipeline
                        << "\ncamera: {position: [0, 0, 5], target: [0, 0, 0], fov: 45}\nambient: [0.1, 0.1, 0.1]\n"
                           "lights:\n  - {name: sun, type: directional, direction: [0, 0, -1], color: [1, 1, 1], power: 0.8}\n"
                           "objects:\n"
                           "  - {name: backdrop, mesh: {type: box, size: [12, 8, 0.1]}, material: tests/data/materials/matte.material.yaml, transform: {position: [0, 0, -1]}}\n"
                           "  - {name: box, mesh: {type: box, size: [0.8, 0.8, 0.8]}, material: data/materials/red_plastic.material.yaml, transform: {position: [-1.2, 0, 0.5], rotation: [0, 0, 20]}}\n";
    const int w = 160, h = 90, frames = 24;
    // A pixel at the box's depth (4.5 m: its centre), for a 45-degree view 90 pixels high.
    const float step = 2.0f * 4.5f * std::tan(glm::radians(22.5f)) / float(h);
    int checked[2] = {0, 0};
    double worst[2] = {0.0, 0.0};
    for (int withMotion = 0; withMotion < 2; ++withMotion) {
        auto taa = load(path.string()), plain = load(path.string());
        ASSERT_TRUE(taa && plain);
        taa->frame().setSwitch("motion_vectors", withMotion == 1);
        plain->frame().setSwitch("taa", false);
        // The backdrop alone (the box far off to the side), against which the box's pixels are found.
        editTransform(*plain, 1, [&](describe::Transform& t) { t.position.x = 100.0f; });
        plain->render(render::FrameSettings{w, h, 0.0f});
        const std::vector<float> backdrop = read(*plain, "resolved", w, h);
        std::vector<std::vector<bool>> covered;
        for (int k = 0; k < frames; ++k) {
            for (render::Renderer* r : {taa.get(), plain.get()}) {
                editTransform(*r, 1, [&](describe::Transform& t) { t.position.x = -1.2f + step * float(k); });
                r->render(render::FrameSettings{w, h, 0.0f});
            }
            const std::vector<float> now = read(*taa, "resolved", w, h), answer = read(*plain, "resolved", w, h);
            ASSERT_EQ(now.size(), answer.size());
            // Where the box is in the unjittered frame.
            std::vector<bool> mask(std::size_t(w * h), false);
            for (std::size_t p = 0; p < mask.size(); ++p)
                for (int c = 0; c < 3; ++c) mask[p] = mask[p] || std::fabs(answer[p * 4 + std::size_t(c)] - backdrop[p * 4 + std::size_t(c)]) > 1.5f / 255.0f;
            covered.push_back(mask);
            if (k < 8) continue;
            for (int y = 1; y + 1 < h; ++y)
                for (int x = 1; x + 1 < w; ++x) {
                    const std::size_t p = std::size_t(y * w + x);
                    bool nextToIt = false, recently = false, before = false;
                    for (int j = -1; j <= 1; ++j)
                        for (int i = -1; i <= 1; ++i) nextToIt = nextToIt || covered[std::size_t(k)][std::size_t((y + j) * w + x + i)];
                    for (int f = k - 3; f < k; ++f) recently = recently || covered[std::size_t(f)][p];
                    for (int f = k - 8; f <= k - 4; ++f) before = before || covered[std::size_t(f)][p];
                    if (nextToIt || recently || !before) continue;
                    ++checked[withMotion];
                    for (int c = 0; c < 3; ++c)
                        worst[withMotion] = std::max(worst[withMotion], double(std::fabs(now[p * 4 + std::size_t(c)] - answer[p * 4 + std::size_t(c)])));
                }
            if (k == frames - 1) save(now, w, h, withMotion ? "taa/moving_box" : "taa/moving_box_without_motion_vectors");
        }
    }
    std::printf("trail: %d pixels uncovered 4-8 frames before; worst difference from the backdrop %.1f/255 (without the motion pass %.1f/255)\n",
                checked[1], worst[1] * 255.0, worst[0] * 255.0);
    EXPECT_GT(checked[1], 1000);
    EXPECT_LE(worst[1], 2.0 / 255.0 + 1e-6);
    EXPECT_GT(worst[0], 2.0 / 255.0) << "the control: without the motion pass the band by the edge keeps a trail";
}

// Specular aliasing: a small glossy metal sphere with a fine normal map, far away, under two suns. Over 16 frames of a
// still camera each pixel of the jittered frames (the tone-mapped image before the resolve) swings as the jitter
// lands on or off a glint; the resolve's swings are at least 4 times smaller (mean per-pixel variance in linear light).
TEST_F(TemporalAa, GlintsOfABumpyGlossySphereFlickerFarLess) {
    const std::string scene = writeScene("glints",
                                         "baseColorFactor: [1, 1, 1, 1], metallicFactor: 1.0, roughnessFactor: 0.08, useNormalTexture: true,"
                                         " normalTexture: data/textures/stone_normal.png, normalUvTransform: [0, 0, 8, 8], normalScale: 1.5",
                                         "camera: {position: [0, 0, 6], target: [0, 0, 0], fov: 45}\nambient: [0.02, 0.02, 0.02]\n"
                                         "environment: {sky: {turbidity: 2.2}, intensity: 1.0}\nlights:\n"
                                         "  - {name: key, type: directional, direction: [-0.3, -0.5, -1], color: [1, 1, 1], power: 4.0}\n"
                                         "  - {name: rim, type: directional, direction: [0.6, 0.2, -1], color: [1, 0.9, 0.8], power: 3.0}\n"
                                         "objects:\n  - {name: ball, mesh: {type: sphere, radius: 0.8, segments: 64, rings: 32}, material: MATERIAL}\n");
    const int w = 160, h = 90;
    auto r = load(scene);
    ASSERT_TRUE(r);
    const int warmup = 2 * render::kJitterSamples, window = 16;
    std::vector<std::vector<float>> jittered, resolved;
    for (int k = 0; k < warmup + window; ++k) {
        r->render(render::FrameSettings{w, h, 0.0f});
        if (k < warmup) continue;
        jittered.push_back(read(*r, "ldr", w, h));
        resolved.push_back(read(*r, "resolved", w, h));
    }
    // The sphere's inside: pixels no jittered frame shows as the cleared background (the corner pixel), so that what
    // varies is shading, not the silhouette.
    // A pixel's variance over the frames, per channel in linear light, summed over the channels.
    auto variance = [&](const std::vector<std::vector<float>>& frames, std::size_t p) {
        double total = 0.0;
        for (int c = 0; c < 3; ++c) {
            double sum = 0.0, squares = 0.0;
            for (const std::vector<float>& f : frames) {
                const double v = srgbToLinear(std::clamp(double(f[p * 4 + std::size_t(c)]), 0.0, 1.0));
                sum += v;
                squares += v * v;
            }
            const double n = double(frames.size());
            total += std::max(0.0, squares / n - (sum / n) * (sum / n));
        }
        return total;
    };
    double before = 0.0, after = 0.0;
    int pixels = 0;
    for (std::size_t p = 0; p < std::size_t(w * h); ++p) {
        bool sphere = true;
        for (const std::vector<float>& f : jittered) {
            bool differs = false;
            for (int c = 0; c < 3; ++c) differs = differs || std::fabs(f[p * 4 + std::size_t(c)] - f[std::size_t(c)]) > 0.03f;
            sphere = sphere && differs;
        }
        if (!sphere) continue;
        ++pixels;
        before += variance(jittered, p);
        after += variance(resolved, p);
    }
    save(jittered.back(), w, h, "taa/glints_jittered");
    save(resolved.back(), w, h, "taa/glints_resolved");
    std::printf("glints: %d sphere pixels, mean variance over %d frames: jittered %.3g, resolved %.3g (%.1fx lower)\n", pixels, window, before / pixels,
                after / pixels, before / std::max(after, 1e-30));
    ASSERT_GT(pixels, 200);
    ASSERT_LT(pixels, w * h / 4);
    EXPECT_GE(before, 4.0 * after);
}

// Motion vectors: a textured box moving right by a pixel a frame keeps its texture. Its history is found where its
// motion variant says the point was (the motion pass), not where the camera alone would put it; without the pass the
// resolve blends each pixel with the texture a pixel to its left, and the clamp only limits how much. Measured over
// the box's inside (2 pixels in from its unjittered silhouette) against the frame drawn without TAA.
TEST_F(TemporalAa, AMovingObjectsOwnMotionKeepsItsTextureSharp) {
    const std::string path = writeScene(
        "bricks", "metallicFactor: 0.0, roughnessFactor: 0.8, useBaseColorTexture: true, baseColorTexture: data/textures/brick_color.png, baseColorUvTransform: [0, 0, 2, 2]",
        "camera: {position: [0, 0, 5], target: [0, 0, 0], fov: 45}\nambient: [0.2, 0.2, 0.2]\n"
        "lights:\n  - {name: sun, type: directional, direction: [0.2, -0.3, -1], color: [1, 1, 1], power: 1.5}\nobjects:\n"
        "  - {name: backdrop, mesh: {type: box, size: [12, 8, 0.1]}, material: tests/data/materials/matte.material.yaml, transform: {position: [0, 0, -1]}}\n"
        "  - {name: box, mesh: {type: box, size: [1.4, 1.4, 0.2]}, material: MATERIAL, transform: {position: [-1.0, 0, 0.5]}}\n");
    const int w = 160, h = 90, frames = 24;
    const float step = 2.0f * 4.5f * std::tan(glm::radians(22.5f)) / float(h);
    double insidePsnr[2] = {0.0, 0.0};
    int insidePixels = 0;
    for (int withMotion = 0; withMotion < 2; ++withMotion) {
        auto taa = load(path), plain = load(path);
        ASSERT_TRUE(taa && plain);
        taa->frame().setSwitch("motion_vectors", withMotion == 1);
        plain->frame().setSwitch("taa", false);
        std::vector<float> now, answer;
        for (int k = 0; k < frames; ++k)
            for (render::Renderer* r : {taa.get(), plain.get()}) {
                editTransform(*r, 1, [&](describe::Transform& t) { t.position.x = -1.0f + step * float(k); });
                r->render(render::FrameSettings{w, h, 0.0f});
            }
        now = read(*taa, "resolved", w, h);
        answer = read(*plain, "resolved", w, h);
        // The box's inside: its pixels in the unjittered frame (the backdrop is grey, the bricks are not), 2 pixels in.
        editTransform(*plain, 1, [&](describe::Transform& t) { t.position.x = 100.0f; });
        plain->render(render::FrameSettings{w, h, 0.0f});
        const std::vector<float> backdrop = read(*plain, "resolved", w, h);
        auto onBox = [&](int x, int y) {
            const std::size_t p = std::size_t(y * w + x);
            for (int c = 0; c < 3; ++c)
                if (std::fabs(answer[p * 4 + std::size_t(c)] - backdrop[p * 4 + std::size_t(c)]) > 1.5f / 255.0f) return true;
            return false;
        };
        std::vector<std::size_t> inside;
        for (int y = 2; y + 2 < h; ++y)
            for (int x = 2; x + 2 < w; ++x) {
                bool all = true;
                for (int j = -2; j <= 2 && all; ++j)
                    for (int i = -2; i <= 2 && all; ++i) all = onBox(x + i, y + j);
                if (all) inside.push_back(std::size_t(y * w + x));
            }
        insidePixels = int(inside.size());
        insidePsnr[withMotion] = psnr(now, answer, inside);
        save(now, w, h, withMotion ? "taa/bricks_motion_vectors" : "taa/bricks_camera_motion_only");
        if (withMotion) save(answer, w, h, "taa/bricks_plain");
    }
    std::printf("moving bricks, inside the box (%d pixels) against the frame without TAA: camera motion only %.2f dB, with its motion vectors %.2f dB\n",
                insidePixels, insidePsnr[0], insidePsnr[1]);
    ASSERT_GT(insidePixels, 400);
    // Measured 51.5 dB with, 39.8 dB without.
    EXPECT_GE(insidePsnr[1], 45.0);
    EXPECT_GE(insidePsnr[1] - insidePsnr[0], 6.0);
}

}  // namespace
}  // namespace tessera::testing
