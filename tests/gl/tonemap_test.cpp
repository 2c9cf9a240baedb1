// Tone mapping (data/effects/tonemap.effect.yaml) against CPU evaluations of each published curve in double
// precision: a uniform environment of known radiance drawn as the background is the whole HDR image, so
// every output pixel is the curve at that radiance, then the sRGB transfer function, quantised.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "gl_fixture.hpp"

namespace tessera::testing {
namespace {

class Tonemap : public GlTest {};

using Curve = glm::dvec3 (*)(glm::dvec3);

glm::dvec3 mul(const double m[3][3], const glm::dvec3& v) {  // row-major m
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z, m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

// Stephen Hill's ACES fit (BakingLab, ACES.hlsl), row-major as published.
glm::dvec3 aces(glm::dvec3 c) {
    static const double in[3][3] = {{0.59719, 0.35458, 0.04823}, {0.07600, 0.90834, 0.01566}, {0.02840, 0.13383, 0.83777}};
    static const double out[3][3] = {{1.60475, -0.53108, -0.07367}, {-0.10208, 1.10813, -0.00605}, {-0.00327, -0.07276, 1.07602}};
    c = mul(in, c);
    const glm::dvec3 a = c * (c + 0.0245786) - 0.000090537, b = c * (0.983729 * c + 0.4329510) + 0.238081;
    return glm::clamp(mul(out, a / b), 0.0, 1.0);
}

// Khronos PBR Neutral, as its specification gives it.
glm::dvec3 neutral(glm::dvec3 c) {
    const double start = 0.8 - 0.04, desaturation = 0.15;
    const double x = std::min({c.r, c.g, c.b});
    const double offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    c -= offset;
    const double peak = std::max({c.r, c.g, c.b});
    if (peak < start) return c;
    const double d = 1.0 - start, newPeak = 1.0 - d * d / (peak + d - start);
    c *= newPeak / peak;
    const double g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
    return glm::mix(c, glm::dvec3(newPeak), g);
}

// AgX base (Sobotka), with the sigmoid's polynomial fit and its inset/outset matrices (here row-major).
glm::dvec3 agx(glm::dvec3 c) {
    static const double inset[3][3] = {{0.842479062253094, 0.0784335999999992, 0.0792237451477643},
                                       {0.0423282422610123, 0.878468636469772, 0.0791661274605434},
                                       {0.0423756549057051, 0.0784336, 0.879142973793104}};
    static const double outset[3][3] = {{1.19687900512017, -0.0980208811401368, -0.0990297440797205},
                                        {-0.0528968517574562, 1.15190312990417, -0.0989611768448433},
                                        {-0.0529716355144438, -0.0980434501171241, 1.15107367264116}};
    const double minEv = -12.47393, maxEv = 4.026069;
    c = mul(inset, glm::max(c, glm::dvec3(1e-10)));
    for (int i = 0; i < 3; ++i) {
        double x = (std::clamp(std::log2(c[i]), minEv, maxEv) - minEv) / (maxEv - minEv);
        const double x2 = x * x, x4 = x2 * x2;
        c[i] = 15.5 * x4 * x2 - 40.14 * x4 * x + 31.96 * x4 - 6.868 * x2 * x + 0.4298 * x2 + 0.1191 * x - 0.00232;
    }
    c = mul(outset, c);
    for (int i = 0; i < 3; ++i) c[i] = std::pow(std::clamp(c[i], 0.0, 1.0), 2.2);
    return c;
}

double srgb(double linear) {
    linear = std::clamp(linear, 0.0, 1.0);
    return linear <= 0.0031308 ? linear * 12.92 : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

struct Probe {
    render::Renderer* renderer;
    // The output's first pixel for a uniform environment of radiance `L` (the image is uniform).
    glm::ivec3 operator()(const glm::dvec3& L) const {
        editEnvironment(*renderer, [&](describe::Environment& e) { e.color = glm::vec3(L); });
        renderer->render({16, 16});
        const asset::ImageData image = renderer->readOutput();
        return {image.bytes[0], image.bytes[1], image.bytes[2]};
    }
};

const std::vector<glm::dvec3> kRadiances = {{0.002, 0.002, 0.002}, {0.02, 0.012, 0.004}, {0.18, 0.18, 0.18}, {0.5, 0.25, 0.05},
                                            {1.0, 1.0, 1.0},      {2.0, 0.6, 0.2},      {6.0, 6.0, 6.0},    {30.0, 12.0, 3.0}};

TEST_F(Tonemap, EachCurveMatchesItsCpuEvaluation) {
    const std::pair<const char*, Curve> curves[] = {{"aces", aces}, {"neutral", neutral}, {"agx", agx}};
    for (const auto& [name, curve] : curves) {
        auto renderer = render::Renderer::create(library(), state(), "tests/data/scenes/tonemap_probe.scene.yaml", logger(),
                                                 std::string("tests/data/pipelines/tonemap_") + name + ".pipeline.yaml");
        ASSERT_TRUE(renderer) << renderer.diagnostics().str();
        const Probe probe{renderer->get()};
        int worst = 0, otherCurveDiffers = 0;
        for (const glm::dvec3& L : kRadiances) {
            const glm::ivec3 got = probe(L);
            const glm::dvec3 mapped = curve(L);
            // A different curve must be told apart: each curve's value is compared with the next one's too.
            const Curve other = curve == aces ? neutral : curve == neutral ? agx : aces;
            const glm::dvec3 otherMapped = other(L);
            for (int c = 0; c < 3; ++c) {
                const int want = static_cast<int>(std::lround(srgb(mapped[c]) * 255.0));
                worst = std::max(worst, std::abs(got[c] - want));
                if (std::abs(static_cast<int>(std::lround(srgb(otherMapped[c]) * 255.0)) - got[c]) > 1) ++otherCurveDiffers;
                EXPECT_LE(std::abs(got[c] - want), 1) << name << " at radiance " << L[c] << " channel " << c << ": " << got[c] << " vs " << want;
            }
        }
        std::printf("tone mapper %s: worst difference from the CPU curve %d steps over %zu radiances; %d channel values tell it from another curve\n",
                    name, worst, kRadiances.size(), otherCurveDiffers);
        EXPECT_GE(otherCurveDiffers, 6) << name << " is not distinguishable from another tone mapper";
    }
}

TEST_F(Tonemap, DitherSpreadsAFlatValueWithoutShiftingIt) {
    auto renderer = render::Renderer::create(library(), state(), "tests/data/scenes/tonemap_probe.scene.yaml", logger());
    ASSERT_TRUE(renderer) << renderer.diagnostics().str();
    render::Renderer& r = **renderer;
    // A radiance between two 8-bit steps: without dither every pixel rounds the same way (a band edge).
    const glm::dvec3 L(0.2071, 0.2071, 0.2071);
    editEnvironment(r, [&](describe::Environment& e) { e.color = glm::vec3(L); });
    effect::Material* tonemap = r.frame().postMaterials().back();
    ASSERT_NE(tonemap, nullptr);
    ASSERT_TRUE(tonemap->set("dither", {1.0f}));
    r.render({64, 64});
    const asset::ImageData image = r.readOutput();
    const double exact = srgb(aces(L).x) * 255.0;
    double sum = 0.0;
    int low = 255, high = 0;
    for (int i = 0; i < 64 * 64; ++i) {
        sum += image.bytes[static_cast<std::size_t>(i) * 4];
        low = std::min<int>(low, image.bytes[static_cast<std::size_t>(i) * 4]);
        high = std::max<int>(high, image.bytes[static_cast<std::size_t>(i) * 4]);
    }
    const double mean = sum / (64 * 64);
    std::printf("dither: exact %.3f, mean %.3f, values %d..%d\n", exact, mean, low, high);
    EXPECT_NEAR(mean, exact, 0.1) << "the dithered image averages to the exact value";
    EXPECT_GE(high - low, 1) << "the dither spreads pixels over neighbouring steps";
    EXPECT_LE(high - low, 3) << "by at most the triangular noise's reach";
}

TEST_F(Tonemap, AnUnknownAxisValueInAPipelineIsAPositionedError) {
    const std::filesystem::path folder = std::filesystem::path(::testing::TempDir()) / "tessera_tonemap_axes";
    std::filesystem::create_directories(folder);
    std::string text;
    {
        std::ifstream in("tests/data/pipelines/tonemap_agx.pipeline.yaml");
        text.assign(std::istreambuf_iterator<char>(in), {});
    }
    text.replace(text.find("TONEMAP: agx"), 12, "TONEMAP: filmic");
    const std::string pipeline = (folder / "filmic.pipeline.yaml").string();
    std::ofstream(pipeline) << text;
    auto renderer = render::Renderer::create(library(), state(), "tests/data/scenes/tonemap_probe.scene.yaml", logger(), pipeline);
    ASSERT_FALSE(renderer);
    const std::string message = renderer.diagnostics().str();
    EXPECT_NE(message.find("filmic.pipeline.yaml:16:21: error: axis 'TONEMAP' has no value 'filmic' (expected: aces, neutral, agx, clamp)"),
              std::string::npos)
        << message;
}

}  // namespace
}  // namespace tessera::testing
