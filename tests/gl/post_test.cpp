// Post-processing tests: bloom falloff and energy (reference vs fast), compute and fragment forms give the
// same image, depth of field keeps the focus plane and blurs the rest, and the chain stays finite.
#include <cmath>

#include "gl_fixture.hpp"

namespace tessera::testing {
namespace {

class Post : public GlTest {
protected:
    struct Frame {
        std::vector<float> pixels;
        int width = 0, height = 0;
        // x, y in GL window coordinates (origin bottom left), as the pattern shader places its pixels.
        float at(int x, int y, int c = 0) const { return pixels[std::size_t(((height - 1 - y) * width + x) * 4 + c)]; }
        float background() const { return at(width - 3, 3); }
    };
    Frame renderTarget(const std::string& scene, const std::string& target, int w, int h,
                       const std::function<void(render::Renderer&)>& tweak = {}) {
        return {renderTargetFloat(scene, target, w, h, tweak), w, h};
    }
    // Bloom alone: the composite minus its scene input, over the whole image.
    static double bloomEnergy(const Frame& bloomed, float background) {
        double sum = 0.0;
        for (int y = 0; y < bloomed.height; ++y)
            for (int x = 0; x < bloomed.width; ++x) sum += bloomed.at(x, y) - background;
        return sum;
    }
};

constexpr int kW = 640, kH = 360;

TEST_F(Post, ReferenceBloomOfOnePixelIsSymmetricAndIgnoresDimPixels) {
    const Frame f = renderTarget("tests/data/scenes/bloom_reference.scene.yaml", "bloomed", kW, kH);
    ASSERT_EQ(f.width, kW);
    const int bx = 160, by = 90;
    for (int d : {1, 3, 6, 10}) {
        const float right = f.at(bx + d, by), left = f.at(bx - d, by), up = f.at(bx, by - d), down = f.at(bx, by + d);
        EXPECT_NEAR(left, right, 1e-3f * right) << "distance " << d;
        EXPECT_NEAR(up, down, 1e-3f * down) << "distance " << d;
        EXPECT_NEAR(left, up, 1e-3f * up) << "distance " << d;
        EXPECT_GT(right, f.background() + 1e-3f) << "the bright pixel must bloom at distance " << d;
    }
    EXPECT_GT(f.at(bx + 3, by), f.at(bx + 6, by)) << "falloff decreases with distance";
    // The dim pixel (0.9, threshold 1.0) adds nothing around it.
    for (int d : {0, 1, 2, 5}) EXPECT_EQ(f.at(520 + d, 270), d == 0 ? f.at(520, 270) : f.background()) << d;
    EXPECT_NEAR(f.at(520, 270), 0.9f, 1e-3f);
}

TEST_F(Post, FastBloomFalloffAndEnergyMatchTheReference) {
    const Frame reference = renderTarget("tests/data/scenes/bloom_reference.scene.yaml", "bloomed", kW, kH);
    const Frame fast = renderTarget("tests/data/scenes/bloom_fast.scene.yaml", "bloomed", kW, kH);
    ASSERT_EQ(fast.width, kW);
    const double eReference = bloomEnergy(reference, reference.background()), eFast = bloomEnergy(fast, fast.background());
    std::printf("bloom energy: reference %.3f, fast %.3f (ratio %.3f)\n", eReference, eFast, eFast / eReference);
    // Both filters are normalised; what differs is the share clamped away at image borders and the half-float
    // rounding of the small tails. Stated tolerance: 10%.
    EXPECT_NEAR(eFast / eReference, 1.0, 0.10);
    // The mip chain's texel grid cannot be centred on a single pixel, so the fast falloff is symmetric only
    // in the aggregate: its energy centroid lies within one pixel of the bright pixel, and it falls off
    // monotonically in all four directions.
    double cx = 0.0, cy = 0.0, total = 0.0;
    for (int y = 0; y < fast.height; ++y)
        for (int x = 0; x < fast.width; ++x) {
            if ((x == 160 && y == 90) || (x == 520 && y == 270)) continue;  // the bright pixel itself, and the dim one
            const double e = fast.at(x, y) - fast.background();
            cx += e * x;
            cy += e * y;
            total += e;
        }
    std::printf("fast bloom centroid offset: %.3f, %.3f px\n", cx / total - 160.0, cy / total - 90.0);
    EXPECT_LT(std::abs(cx / total - 160.0), 1.0);
    EXPECT_LT(std::abs(cy / total - 90.0), 1.0);
    for (auto [dx, dy] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}})
        for (int d : {2, 8, 32}) {
            EXPECT_GT(fast.at(160 + dx * d, 90 + dy * d), fast.at(160 + dx * d * 2, 90 + dy * d * 2)) << dx << "," << dy << " at " << d;
            EXPECT_GT(fast.at(160 + dx * d, 90 + dy * d), fast.background()) << dx << "," << dy << " at " << d;
        }
    for (int d : {1, 2, 3}) EXPECT_EQ(fast.at(520 + d, 270), fast.background()) << "dim pixel adds nothing";
}

TEST_F(Post, ComputeAndFragmentFormsGiveTheSameImage) {
    for (const char* scene : {"tests/data/scenes/bloom_fast.scene.yaml", "tests/data/scenes/bloom_reference.scene.yaml"}) {
        const Frame fragment = renderTarget(scene, "ldr", 320, 180);
        const Frame compute = renderTarget(scene, "ldr", 320, 180, [](render::Renderer& r) { r.frame().setComputePost(true); });
        ASSERT_EQ(fragment.pixels.size(), compute.pixels.size());
        double worst = 0.0;
        for (std::size_t i = 0; i < fragment.pixels.size(); ++i) worst = std::max(worst, double(std::abs(fragment.pixels[i] - compute.pixels[i])));
        EXPECT_LE(worst, 1.0 / 255.0) << scene;
    }
    const asset::ImageData fragmentTemple = renderScene("data/scenes/temple.scene.yaml", 192, 108);
    const asset::ImageData computeTemple =
        renderScene("data/scenes/temple.scene.yaml", 192, 108, 0.0f, [](render::Renderer& r) { r.frame().setComputePost(true); });
    const tools::CompareResult r = tools::compareImages(fragmentTemple, computeTemple, 1);
    EXPECT_TRUE(r.passes(1.0)) << r.str();
    // At one sample (medium) the passes into the scene target run their compute forms too: ambient occlusion applied
    // and the fog, which blend into it by hand (the target read and written as an image).
    auto medium = [](bool compute) {
        return [compute](render::Renderer& r) {
            ASSERT_FALSE(r.setQuality("medium").hasErrors());
            r.frame().setComputePost(compute);
        };
    };
    const asset::ImageData fragmentMedium = renderScene("data/scenes/temple.scene.yaml", 192, 108, 0.0f, medium(false));
    const asset::ImageData computeMedium = renderScene("data/scenes/temple.scene.yaml", 192, 108, 0.0f, medium(true));
    const tools::CompareResult m = tools::compareImages(fragmentMedium, computeMedium, 1);
    EXPECT_TRUE(m.passes(1.0)) << m.str();
    const tools::CompareResult notTheSame = tools::compareImages(fragmentMedium, fragmentTemple, 1);
    EXPECT_FALSE(notTheSame.passes(1.0)) << "medium and high must differ, or the check above proves nothing";
}

TEST_F(Post, ExtremeInputsStayFiniteThroughTheWholeChain) {
    for (const char* scene : {"tests/data/scenes/bloom_fast.scene.yaml", "tests/data/scenes/bloom_reference.scene.yaml"})
        for (const char* target : {"bright", "bloomed", "dof", "ldr"}) {
            const Frame f = renderTarget(scene, target, 320, 180, [](render::Renderer& r) {
                r.frame().setSwitch("dof", true);
                ASSERT_TRUE(r.frame().postMaterials()[0]->set("mode", {1.0f}));
                ASSERT_TRUE(r.frame().postMaterials()[0]->set("brightValue", {60000.0f}));
            });
            ASSERT_FALSE(f.pixels.empty());
            int bad = 0;
            for (float v : f.pixels) bad += std::isfinite(v) ? 0 : 1;
            EXPECT_EQ(bad, 0) << scene << " target " << target;
        }
}

double psnr(const std::vector<float>& a, const std::vector<float>& b, int w, int x0, int x1, int y0, int y1) {
    double sq = 0.0;
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            for (int c = 0; c < 3; ++c) {
                const double d = a[std::size_t((y * w + x) * 4 + c)] - b[std::size_t((y * w + x) * 4 + c)];
                sq += d * d;
                ++n;
            }
    return sq == 0.0 ? 200.0 : 10.0 * std::log10(1.0 / (sq / n));
}

TEST_F(Post, DepthOfFieldKeepsTheFocusPlaneAndBlursTheOthers) {
    const int w = 320, h = 180;
    // Focus comes from the scene's camera (focus_distance 18, focus_range 8): the renderer sets it each frame.
    auto focus = [](render::Renderer& r) { r.frame().setSwitch("bloom", false); };
    const Frame on = renderTarget("tests/data/scenes/dof_planes.scene.yaml", "ldr", w, h, focus);
    const Frame off = renderTarget("tests/data/scenes/dof_planes.scene.yaml", "ldr", w, h, [&](render::Renderer& r) {
        focus(r);
        r.frame().setSwitch("dof", false);
    });
    ASSERT_EQ(on.pixels.size(), off.pixels.size());
    // The focus plane covers x 68..155, y 58..122 of the view (top row first); keep a margin from its edges.
    const double inFocus = psnr(on.pixels, off.pixels, w, 80, 144, 66, 114);
    const double farAway = psnr(on.pixels, off.pixels, w, 200, 270, 20, 160);
    std::printf("DOF PSNR against DOF off: focus plane %.1f dB, far plane %.1f dB\n", inFocus, farAway);
    EXPECT_GT(inFocus, 40.0);
    EXPECT_LT(farAway, 30.0) << "the far plane must be blurred";
}

// The thin lens, against the lens equation: a sharp white-to-black edge on a wall at 20 m, focused at 5 m through
// a 68 mm lens (fov 20 on a 24 mm sensor) at f/0.5. The circle of confusion's diameter on the sensor is
// A f |z - S| / (z (S - f)) with A = f / N; its radius in pixels is that over the sensor's height times the image's.
// A disc of radius r blurs an edge into the share of the disc on one side of a line: the profile's 10-90% width
// is 2 x r, where x solves the segment area (acos(x) - x sqrt(1 - x^2)) / pi = 0.1. The gather samples the
// disc by a spiral of taps, so the width is compared within 20%. Both forms: the full-resolution gather, and the
// default half-resolution gather with its composite.
class PostLens : public Post, public ::testing::WithParamInterface<const char*> {};

TEST_P(PostLens, DepthOfFieldBlursAnEdgeByTheThinLensCircleOfConfusion) {
    const int w = 320, h = 180;
    const std::string scene = GetParam();
    const Frame blurred = renderTarget(scene, "dof", w, h);
    const Frame sharp = renderTarget(scene, "dof", w, h, [](render::Renderer& r) { editCamera(r, [&](describe::Camera& c) { c.aperture = 64.0f; }); });
    const double f = 0.5 * 0.024 / std::tan(10.0 * 3.14159265358979 / 180.0), N = 0.5, S = 5.0, z = 20.0;
    const double diameterOnSensor = (f / N) * f * std::abs(z - S) / (z * (S - f));
    const double radius = 0.5 * diameterOnSensor / 0.024 * h;
    double x = 0.5;  // bisection of the disc segment's area share = 0.1
    for (double lo = 0.0, hi = 1.0, i = 0; i < 60; ++i) {
        x = 0.5 * (lo + hi);
        ((std::acos(x) - x * std::sqrt(1.0 - x * x)) / 3.14159265358979 > 0.1 ? lo : hi) = x;
    }
    const double expectedWidth = 2.0 * x * radius;
    auto width1090 = [&](const Frame& frame) {
        double total = 0.0;
        for (int y = 60; y < 120; ++y) {
            const double white = frame.at(20, y), black = frame.at(w - 21, y);
            double first = -1.0, last = -1.0;
            for (int px = 1; px < w; ++px) {  // linear interpolation of where the profile crosses 90% and 10%
                const double a = (frame.at(px - 1, y) - black) / (white - black), b = (frame.at(px, y) - black) / (white - black);
                if (first < 0.0 && a >= 0.9 && b < 0.9) first = px - 1 + (a - 0.9) / (a - b);
                if (last < 0.0 && a >= 0.1 && b < 0.1) last = px - 1 + (a - 0.1) / (a - b);
            }
            total += last - first;
        }
        return total / 60.0;
    };
    const double measured = width1090(blurred), sharpWidth = width1090(sharp);
    std::printf("%s thin lens: circle of confusion radius %.2f px, 10-90%% edge width expected %.2f px, measured %.2f px (at f/64: %.2f px)\n", scene.c_str(), radius,
                expectedWidth, measured, sharpWidth);
    EXPECT_GT(radius, 4.0);  // a blur worth measuring, inside the effect's 16 px limit set by the probe pipeline
    EXPECT_LT(radius, 15.0);
    EXPECT_NEAR(measured, expectedWidth, 0.2 * expectedWidth);
    EXPECT_LT(sharpWidth, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Forms, PostLens, ::testing::Values("tests/data/scenes/dof_lens.scene.yaml", "tests/data/scenes/dof_lens_half.scene.yaml"),
                         [](const auto& info) { return std::string(info.index == 0 ? "FullResolution" : "HalfResolution"); });

TEST_F(Post, TempleWithBloomAndDepthOfFieldMatchesGolden) {
    const asset::ImageData image = renderScene("data/scenes/temple.scene.yaml", 320, 180);
    writeArtifact(image, "temple_post");
    expectMatchesGolden(image, "temple_post");
    // Control: the seed's linear depth of field (full blur 10 m from the focus) instead of the temple camera's lens,
    // at f/2.8 and 26 mm nearly all sharp, as a wide shot through a real lens is.
    expectRejectedByGolden(renderScene("data/scenes/temple.scene.yaml", 320, 180, 0.0f, [](render::Renderer& r) { editCamera(r, [&](describe::Camera& c) { c.focusRange = 10.0f; }); }, true),
                           "temple_post");
}

}  // namespace
}  // namespace tessera::testing
