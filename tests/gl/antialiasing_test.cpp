// Anti-aliasing (issue #18) against an independent answer: the same view rendered 4x larger without AA and
// box-filtered down (16 ordered samples a pixel). Quality is the PSNR over edge pixels, where that reference
// has local contrast; MSAA must gain at least 6 dB of it over no AA.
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

class Antialiasing : public GlTest {
protected:
    static constexpr const char* kScene = "tests/data/scenes/aa_edges.scene.yaml";
    // The scene with another pipeline, written where the tests may write.
    static std::string withPipeline(const std::string& pipeline) {
        std::ifstream in(kScene);
        std::stringstream text;
        text << in.rdbuf();
        std::string s = text.str();
        const std::string from = "tests/data/pipelines/hdr.pipeline.yaml";
        s.replace(s.find(from), from.size(), pipeline);
        const fs::path path = fs::path(::testing::TempDir()) / ("aa_" + fs::path(pipeline).stem().stem().string() + ".scene.yaml");
        std::ofstream(path) << s;
        return path.string();
    }
};

TEST_F(Antialiasing, MsaaGainsAtLeast6DbAndFxaaGainsOfEdgePsnrOverNoAa) {
    const int w = 160, h = 90, factor = 4;
    const std::vector<float> big = renderTargetFloat(kScene, "hdr", w * factor, h * factor);
    ASSERT_EQ(big.size(), std::size_t(w * h * factor * factor * 4));
    const std::vector<float> reference = boxFilter(big, w, h, factor);
    std::vector<std::size_t> edges, interior;
    splitEdges(reference, w, h, edges, interior);
    ASSERT_GT(edges.size(), 300u) << "the scene must have silhouettes to measure";

    const std::vector<float> plain = renderTargetFloat(kScene, "hdr", w, h);
    const std::vector<float> msaa = renderTargetFloat(withPipeline("tests/data/pipelines/hdr_msaa.pipeline.yaml"), "hdr", w, h);
    const std::vector<float> fxaa = renderTargetFloat(withPipeline("tests/data/pipelines/hdr_fxaa.pipeline.yaml"), "aa", w, h);
    ASSERT_EQ(plain.size(), std::size_t(w * h * 4));
    ASSERT_EQ(msaa.size(), plain.size());
    ASSERT_EQ(fxaa.size(), plain.size());
    const double none = psnr(plain, reference, edges), four = psnr(msaa, reference, edges), fast = psnr(fxaa, reference, edges);
    std::printf("edge PSNR over %zu edge pixels: no AA %.2f dB, MSAA 4x %.2f dB (+%.2f dB), FXAA %.2f dB (+%.2f dB); interior: no AA %.2f dB, "
                "MSAA %.2f dB, FXAA %.2f dB\n",
                edges.size(), none, four, four - none, fast, fast - none, psnr(plain, reference, interior), psnr(msaa, reference, interior),
                psnr(fxaa, reference, interior));
    EXPECT_GE(four - none, 6.0);
    // That is the default: the forward pipeline draws its scene target at the samples measured here (its 'high'
    // quality; 'low', for software renderers, draws one).
    auto forward = describe::loadPipeline("data/pipelines/forward.pipeline.yaml", roots());
    ASSERT_TRUE(forward.ok()) << forward.diagnostics().str();
    auto measured = describe::loadPipeline("tests/data/pipelines/hdr_msaa.pipeline.yaml", roots());
    ASSERT_TRUE(measured.ok()) << measured.diagnostics().str();
    EXPECT_EQ(forward->target("hdr")->samples, measured->target("hdr")->samples);
    // MSAA shades once a pixel: away from edges it is the plain image.
    EXPECT_GT(psnr(msaa, plain, interior), 45.0);
    // FXAA: better edges, and the flat interior left nearly alone.
    EXPECT_GE(fast - none, 1.0);
    EXPECT_GT(psnr(fxaa, plain, interior), 40.0);
    // The compute form is the same filter.
    const std::vector<float> fxaaCompute = renderTargetFloat(withPipeline("tests/data/pipelines/hdr_fxaa_compute.pipeline.yaml"), "aa", w, h);
    ASSERT_EQ(fxaaCompute.size(), fxaa.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < fxaa.size(); ++i) worst = std::max(worst, double(std::fabs(fxaa[i] - fxaaCompute[i])));
    EXPECT_LT(worst, 1.0 / 255.0) << "compute and fragment FXAA differ by " << worst;
}

// Alpha-to-coverage for masked materials: discs cut out of a pane at alphaCutoff 0.5 (their alpha falls from 1 to 0
// over 8 texels around the radius, magnified and filtered), tiled over a pane that fills the view. MSAA alone does
// not smooth their edges (the alpha test keeps or drops a whole pixel); alpha-to-coverage turns the alpha ramp
// into samples. Reference: the plain alpha test rendered 4x larger and box-filtered. On one sample the material
// with alpha-to-coverage is the alpha test exactly.
TEST_F(Antialiasing, AlphaToCoverageSmoothsMaskedEdgesUnderMsaa) {
    const fs::path dir = fs::path(::testing::TempDir()) / "tessera_aa_mask";
    fs::create_directories(dir);
    asset::ImageData disc = asset::ImageData::allocate(64, 64, 4, asset::PixelType::U8);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            for (int c = 0; c < 3; ++c) disc.setSample(x, y, c, 1.0f);
            const double r = std::hypot(x + 0.5 - 32.0, y + 0.5 - 32.0);
            disc.setSample(x, y, 3, float(std::clamp(0.5 + (24.0 - r) / 8.0, 0.0, 1.0)));
        }
    ASSERT_TRUE(asset::writePng((dir / "disc.png").string(), disc));
    auto scene = [&](const std::string& name, const std::string& pipeline, bool coverage) {
        const fs::path material = dir / (name + ".material.yaml");
        std::ofstream(material) << "schema: material/1\neffect: data/effects/pbr.effect.yaml\naxes: {ALPHA_MODE: mask}\n"
                                << (coverage ? "state: {alpha_to_coverage: true}\n" : "")
                                << "parameters: {baseColorFactor: [0, 0, 0, 1], metallicFactor: 0, emissiveFactor: [1, 0.5, 0.25], alphaCutoff: 0.5,"
                                   " useBaseColorTexture: true, baseColorUvTransform: [0, 0, 0.5, 0.5], baseColorTexture: '"
                                << (dir / "disc.png").string() << "'}\n";
        const fs::path path = dir / (name + ".scene.yaml");
        std::ofstream(path) << "schema: scene/1\npipeline: " << pipeline
                            << "\ncamera: {position: [0, 0, 3], target: [0, 0, 0], fov: 45}\nambient: [0, 0, 0]\nobjects:\n"
                               "  - {name: pane, mesh: {type: box, size: [6, 6, 0.01]}, material: '"
                            << material.string() << "', transform: {rotation: [0, 0, 25]}}\n";
        return path.string();
    };
    const std::string plainPipeline = "tests/data/pipelines/hdr.pipeline.yaml", msaaPipeline = "tests/data/pipelines/hdr_msaa.pipeline.yaml";
    const int w = 160, h = 90, factor = 4;
    const std::vector<float> big = renderTargetFloat(scene("reference", plainPipeline, false), "hdr", w * factor, h * factor);
    ASSERT_EQ(big.size(), std::size_t(w * h * factor * factor * 4));
    const std::vector<float> reference = boxFilter(big, w, h, factor);
    std::vector<std::size_t> edges, interior;
    splitEdges(reference, w, h, edges, interior);
    ASSERT_GT(edges.size(), 300u) << "the cut-out must have edges to measure";
    const std::vector<float> test = renderTargetFloat(scene("test", plainPipeline, false), "hdr", w, h);
    const std::vector<float> msaa = renderTargetFloat(scene("msaa", msaaPipeline, false), "hdr", w, h);
    const std::vector<float> coverage = renderTargetFloat(scene("coverage", msaaPipeline, true), "hdr", w, h);
    const std::vector<float> coverageOneSample = renderTargetFloat(scene("coverage1", plainPipeline, true), "hdr", w, h);
    ASSERT_EQ(test.size(), std::size_t(w * h * 4));
    ASSERT_EQ(msaa.size(), test.size());
    ASSERT_EQ(coverage.size(), test.size());
    ASSERT_EQ(coverageOneSample.size(), test.size());
    auto save = [&](const std::vector<float>& image, const char* name) {
        asset::ImageData out = asset::ImageData::allocate(w, h, 4, asset::PixelType::U8);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < 4; ++c) out.setSample(x, y, c, c == 3 ? 1.0f : float(channel(image, std::size_t(y * w + x), c)));
        writeArtifact(out, name);
    };
    save(reference, "aa_mask_reference");
    save(msaa, "aa_mask_msaa");
    save(coverage, "aa_mask_coverage");
    const double none = psnr(test, reference, edges), four = psnr(msaa, reference, edges), a2c = psnr(coverage, reference, edges);
    std::printf("masked edge PSNR over %zu edge pixels: alpha test %.2f dB, MSAA 4x %.2f dB, MSAA 4x + alpha-to-coverage %.2f dB (+%.2f dB)\n",
                edges.size(), none, four, a2c, a2c - none);
    EXPECT_LT(four - none, 1.0) << "MSAA alone keeps or drops whole pixels of a cut-out";
    // Measured +5.3 dB on llvmpipe (4 samples give 5 levels of coverage); the ramp by fwidth(), which is too wide
    // on diagonals, gave +3.4 dB.
    EXPECT_GE(a2c - none, 4.0);
    int differ = 0;
    for (std::size_t i = 0; i < test.size(); ++i) differ += test[i] != coverageOneSample[i];
    EXPECT_EQ(differ, 0) << "on one sample alpha-to-coverage must be the alpha test";
}

}  // namespace
}  // namespace tessera::testing
