// The environment (engine/render/environment.hpp) against answers computed independently on the CPU: the
// GGX-prefiltered levels against a brute-force integral over every texel of the source cube, the irradiance
// of an environment whose integral has a closed form, the sky's brightest direction against its sun, height fog
// against its extinction integrated along each pixel's ray.
#include <cmath>
#include <cstdio>
#include <fstream>

#include "gl_fixture.hpp"
#include "pixel_rays.hpp"
#include "tessera/asset/hdr_image.hpp"

namespace tessera::testing {
namespace {

class Environment : public GlTest {};

constexpr double kPi = 3.14159265358979323846;

// GL's cube face directions (the GL spec's table 8.19), as shaders/include/tessera/cubemap.glsl has them.
glm::dvec3 cubeDirection(int face, double s, double t) {
    glm::dvec3 d;
    switch (face) {
        case 0: d = {1.0, -t, -s}; break;
        case 1: d = {-1.0, -t, s}; break;
        case 2: d = {s, 1.0, t}; break;
        case 3: d = {s, -1.0, -t}; break;
        case 4: d = {s, -t, 1.0}; break;
        default: d = {-s, -t, -1.0}; break;
    }
    return glm::normalize(d);
}

struct CubeLevel {
    int size = 0;
    std::vector<float> rgba;  // faces one after another, rows as GL stores them (t grows with the row)
    [[nodiscard]] glm::dvec3 texel(int face, int x, int y) const {
        const std::size_t i = ((static_cast<std::size_t>(face) * size + y) * size + x) * 4;
        return {rgba[i], rgba[i + 1], rgba[i + 2]};
    }
};

CubeLevel readLevel(const gl::Texture& cube, int level) {
    CubeLevel out;
    out.size = std::max(1, cube.width() >> level);
    out.rgba.resize(static_cast<std::size_t>(out.size) * out.size * 6 * 4);
    cube.readLevel(level, GL_RGBA, GL_FLOAT, out.rgba.size() * sizeof(float), out.rgba.data());
    return out;
}

// Every texel of the source as a direction, radiance and solid angle.
struct SourceTexel {
    glm::dvec3 direction, radiance;
    double solidAngle;
};
std::vector<SourceTexel> sourceTexels(const CubeLevel& source) {
    std::vector<SourceTexel> out;
    for (int face = 0; face < 6; ++face)
        for (int y = 0; y < source.size; ++y)
            for (int x = 0; x < source.size; ++x) {
                const double s = (x + 0.5) / source.size * 2.0 - 1.0, t = (y + 0.5) / source.size * 2.0 - 1.0;
                const double d = 1.0 + s * s + t * t, edge = 2.0 / source.size;
                out.push_back({cubeDirection(face, s, t), source.texel(face, x, y), edge * edge / (d * std::sqrt(d))});
            }
    return out;
}

// What the prefiltered level holds along N (split sum with N = V = R): the radiance averaged with weight
// D(h) N.L over the hemisphere (the density GGX importance sampling draws L with, times N.L), by brute force
// over every source texel.
glm::dvec3 prefilteredReference(const std::vector<SourceTexel>& texels, const glm::dvec3& N, double perceptualRoughness) {
    const double a = perceptualRoughness * perceptualRoughness, a2 = a * a;
    glm::dvec3 sum(0.0);
    double weight = 0.0;
    for (const SourceTexel& t : texels) {
        const double NoL = glm::dot(N, t.direction);
        if (NoL <= 0.0) continue;
        const glm::dvec3 H = glm::normalize(N + t.direction);
        const double NoH = glm::dot(N, H);
        const double f = NoH * NoH * (a2 - 1.0) + 1.0;
        const double w = a2 / (kPi * f * f) * NoL * t.solidAngle;  // D / 4 from the pdf cancels in the ratio
        sum += t.radiance * w;
        weight += w;
    }
    return sum / weight;
}

// RMS and worst relative error of one prefiltered level against the reference (every `step`th texel).
struct LevelError {
    double rms = 0.0, worst = 0.0;
    int count = 0;
};
LevelError prefilterError(const render::EnvironmentLighting& env, const std::vector<SourceTexel>& texels, int level, int step) {
    const double roughness = level / 4.0;
    const CubeLevel gpu = readLevel(env.prefiltered(), level);
    LevelError e;
    double squared = 0.0;
    for (int face = 0; face < 6; ++face)
        for (int y = 0; y < gpu.size; y += step)
            for (int x = 0; x < gpu.size; x += step) {
                const double s = (x + 0.5) / gpu.size * 2.0 - 1.0, t = (y + 0.5) / gpu.size * 2.0 - 1.0;
                const glm::dvec3 want = prefilteredReference(texels, cubeDirection(face, s, t), roughness);
                const glm::dvec3 got = gpu.texel(face, x, y);
                for (int c = 0; c < 3; ++c) {
                    const double relative = (got[c] - want[c]) / want[c];
                    squared += relative * relative;
                    e.worst = std::max(e.worst, std::abs(relative));
                    ++e.count;
                }
            }
    e.rms = std::sqrt(squared / e.count);
    return e;
}

TEST_F(Environment, PrefilteredLevelsMatchABruteForceIntegral) {
    // The generated environment's sun (radiance 40, 5 degrees wide, a few source texels) is the hard case:
    // few samples or a wrong source level show as noise or blur around it.
    auto renderer = render::Renderer::create(library(), state(), "tests/data/scenes/env_hdr64.scene.yaml", logger());
    ASSERT_TRUE(renderer) << renderer.diagnostics().str();
    // Built here from the scene the renderer loaded (as its own was), so the control below can change its samples.
    render::EnvironmentLighting env;
    ASSERT_FALSE(env.prepare(library(), state(), false).hasErrors());
    ASSERT_FALSE(env.update((*renderer)->scene().desc(), library(), state()).hasErrors());
    EXPECT_EQ(readLevel(env.prefiltered(), 2).rgba, readLevel((*renderer)->scene().environment().prefiltered(), 2).rgba) << "built as the renderer built its own";
    ASSERT_TRUE(env.prefiltered());
    ASSERT_EQ(env.prefiltered().levels(), render::kEnvironmentLevels);
    const std::vector<SourceTexel> texels = sourceTexels(readLevel(env.source(), 0));
    std::printf("environment build (64-texel cube from a 256x128 .hdr, first level %d samples): %.1f ms\n", env.settings.samples,
                env.lastBuildMilliseconds());
    // Level 0 is the source itself.
    EXPECT_EQ(readLevel(env.prefiltered(), 0).rgba, readLevel(env.source(), 0).rgba);
    for (int level : {1, 2, 4}) {
        const LevelError e = prefilterError(env, texels, level, level == 1 ? 2 : 1);  // every other texel of level 1: quicker
        std::printf("prefiltered roughness %.2f: RMS relative error %.4f, worst %.4f over %d texel channels\n", level / 4.0, e.rms, e.worst, e.count);
        EXPECT_LE(e.rms, 0.02) << "roughness " << level / 4.0;
    }
    // Control: a sixty-fourth of the samples (256 at roughness 1) must fail the same bound.
    env.settings.samples = 4;
    ASSERT_FALSE(env.update((*renderer)->scene().desc(), library(), state()).hasErrors());
    const LevelError control = prefilterError(env, texels, 4, 1);
    std::printf("control, 256 samples at roughness 1: RMS relative error %.4f\n", control.rms);
    EXPECT_GT(control.rms, 0.02);
}

// KHR_materials_sheen's environment: each level against the radiance averaged with weight D_charlie(N.H) N.L (Estevez
// and Kulla's distribution, H between N and L) by brute force over every source texel. The Charlie lobe of low roughness
// lies along the horizon of N, so this is also the case GGX-style sampling would get wrong.
TEST_F(Environment, SheenLevelsMatchABruteForceCharlieIntegral) {
    auto renderer = render::Renderer::create(library(), state(), "tests/data/scenes/env_hdr64.scene.yaml", logger());
    ASSERT_TRUE(renderer) << renderer.diagnostics().str();
    const render::EnvironmentLighting& env = (*renderer)->scene().environment();
    ASSERT_TRUE(env.sheen());
    ASSERT_EQ(env.sheen().width(), render::kSheenCubeSize);
    const std::vector<SourceTexel> texels = sourceTexels(readLevel(env.source(), 0));
    for (int level : {0, 2, 4}) {
        const double roughness = std::max(level / 4.0, 0.07), a = roughness * roughness;
        const CubeLevel gpu = readLevel(env.sheen(), level);
        double squared = 0.0, worst = 0.0, againstGgx = 0.0;
        int count = 0;
        for (int face = 0; face < 6; ++face)
            for (int y = 0; y < gpu.size; ++y)
                for (int x = 0; x < gpu.size; ++x) {
                    const glm::dvec3 N = cubeDirection(face, (x + 0.5) / gpu.size * 2.0 - 1.0, (y + 0.5) / gpu.size * 2.0 - 1.0);
                    glm::dvec3 sum(0.0);
                    double weight = 0.0;
                    for (const SourceTexel& t : texels) {
                        const double NoL = glm::dot(N, t.direction);
                        if (NoL <= 0.0) continue;
                        const double NoH = glm::dot(N, glm::normalize(N + t.direction));
                        const double w = (2.0 + 1.0 / a) * std::pow(1.0 - NoH * NoH, 0.5 / a) / (2.0 * kPi) * NoL * t.solidAngle;
                        sum += t.radiance * w;
                        weight += w;
                    }
                    const glm::dvec3 want = sum / weight, ggx = prefilteredReference(texels, N, roughness);
                    const glm::dvec3 got = gpu.texel(face, x, y);
                    for (int c = 0; c < 3; ++c) {
                        const double relative = (got[c] - want[c]) / want[c];
                        squared += relative * relative;
                        worst = std::max(worst, std::abs(relative));
                        againstGgx += std::pow((ggx[c] - want[c]) / want[c], 2.0);
                        ++count;
                    }
                }
        const double rms = std::sqrt(squared / count), ggxRms = std::sqrt(againstGgx / count);
        std::printf("sheen level %d (roughness %.2f): RMS relative error %.4f, worst %.4f; the GGX lobe's average would be off by %.3f RMS\n", level,
                    roughness, rms, worst, ggxRms);
        EXPECT_LE(rms, 0.03) << "level " << level;
        EXPECT_GT(ggxRms, 3.0 * rms) << "the Charlie lobe must differ from what the GGX cube holds";
    }
}

// L(d) = 1 + 0.5 d.y + 0.25 d.x + 0.3 d.z^2 (red), 0.8 + 0.2 d.z (green), 1 (blue): bands 0-2 only, so its
// irradiance is exact in 9 coefficients: E(n) = pi (1 + 0.1) + 2 pi / 3 (0.5 n.y + 0.25 n.x) + 0.3 pi / 4 (n.z^2 - 1/3)
// (d.z^2 = 1/3 + (d.z^2 - 1/3), the second a band-2 function), and for green pi 0.8 + 2 pi / 3 0.2 n.z.
glm::dvec3 analyticRadiance(const glm::dvec3& d) { return {1.0 + 0.5 * d.y + 0.25 * d.x + 0.3 * d.z * d.z, 0.8 + 0.2 * d.z, 1.0}; }
glm::dvec3 analyticIrradiance(const glm::dvec3& n) {
    return {kPi * (1.0 + 0.1) + 2.0 * kPi / 3.0 * (0.5 * n.y + 0.25 * n.x) + 0.3 * kPi / 4.0 * (n.z * n.z - 1.0 / 3.0),
            kPi * 0.8 + 2.0 * kPi / 3.0 * 0.2 * n.z, kPi};
}

glm::dvec3 evaluateSh(const std::array<glm::vec3, 9>& c, const glm::dvec3& n) {
    const double basis[9] = {0.282095,
                             0.488603 * n.y,
                             0.488603 * n.z,
                             0.488603 * n.x,
                             1.092548 * n.x * n.y,
                             1.092548 * n.y * n.z,
                             0.315392 * (3.0 * n.z * n.z - 1.0),
                             1.092548 * n.x * n.z,
                             0.546274 * (n.x * n.x - n.y * n.y)};
    glm::dvec3 e(0.0);
    for (int i = 0; i < 9; ++i) e += glm::dvec3(c[static_cast<std::size_t>(i)]) * basis[i];
    return e;
}

TEST_F(Environment, IrradianceOfAnAnalyticEnvironmentMatchesItsClosedForm) {
    // The environment as an equirectangular .hdr (u: longitude from -Z through +X, v: from +Y down).
    const int w = 512, h = 256;
    asset::ImageData image = asset::ImageData::allocate(w, h, 3, asset::PixelType::F32);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double phi = ((x + 0.5) / w - 0.5) * 2.0 * kPi, theta = (y + 0.5) / h * kPi;
            const glm::dvec3 d(std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi));
            const glm::dvec3 L = analyticRadiance(d);
            for (int c = 0; c < 3; ++c) image.setSample(x, y, c, static_cast<float>(L[c]));
        }
    const std::filesystem::path folder = std::filesystem::path(::testing::TempDir()) / "tessera_environment_test";
    std::filesystem::create_directories(folder);
    const std::vector<std::uint8_t> hdr = asset::encodeHdr(image);
    std::ofstream(folder / "analytic.hdr", std::ios::binary).write(reinterpret_cast<const char*>(hdr.data()), static_cast<std::streamsize>(hdr.size()));
    const std::string scene = (folder / "analytic.scene.yaml").string();
    std::ofstream(scene) << "schema: scene/1\npipeline: data/pipelines/forward.pipeline.yaml\nenvironment: {image: '" << (folder / "analytic.hdr").string()
                         << "', size: 64}\n";
    auto renderer = render::Renderer::create(library(), state(), scene, logger());
    ASSERT_TRUE(renderer) << renderer.diagnostics().str();
    const auto& sh = (*renderer)->scene().environment().irradianceSh();
    double worst = 0.0;
    for (int i = 0; i < 200; ++i) {
        // Directions spread over the sphere (a spiral), poles and grazing ones included.
        const double z = 1.0 - (i + 0.5) / 100.0, r = std::sqrt(std::max(0.0, 1.0 - z * z)), a = i * 2.39996323;
        const glm::dvec3 n(r * std::cos(a), z, r * std::sin(a));
        const glm::dvec3 got = evaluateSh(sh, n), want = analyticIrradiance(n);
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(got[c] - want[c]) / want[c]);
    }
    std::printf("SH irradiance of the analytic environment: worst relative error %.4f over 200 normals\n", worst);
    EXPECT_LE(worst, 0.01);
    // A uniform environment's irradiance is pi times its radiance at every normal, exactly.
    const auto uniform = render::irradianceShOfUniform(glm::vec3(0.7f));
    EXPECT_NEAR(evaluateSh(uniform, {0.3, -0.9, 0.316}).x, kPi * 0.7, 1e-5);
}

glm::dvec3 brightestDirection(const CubeLevel& level) {
    double best = -1.0;
    glm::dvec3 direction(0.0);
    for (int face = 0; face < 6; ++face)
        for (int y = 0; y < level.size; ++y)
            for (int x = 0; x < level.size; ++x) {
                const glm::dvec3 L = level.texel(face, x, y);
                if (L.x + L.y + L.z > best) {
                    best = L.x + L.y + L.z;
                    direction = cubeDirection(face, (x + 0.5) / level.size * 2.0 - 1.0, (y + 0.5) / level.size * 2.0 - 1.0);
                }
            }
    return direction;
}

double degreesBetween(const glm::dvec3& a, const glm::dvec3& b) { return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180.0 / kPi; }

TEST_F(Environment, TheSkyFollowsItsSunAndIsRebuiltWhenTheSunMoves) {
    auto renderer = render::Renderer::create(library(), state(), "tests/data/scenes/env_sky.scene.yaml", logger());
    ASSERT_TRUE(renderer) << renderer.diagnostics().str();
    render::Renderer& r = **renderer;
    const int builds = r.scene().environment().builds();
    const glm::dvec3 sun = -glm::dvec3(r.scene().desc().lights[0].direction);
    // Preetham's sky is brightest around the sun (the circumsolar term), within a texel or two of it.
    EXPECT_LT(degreesBetween(brightestDirection(readLevel(r.scene().environment().source(), 0)), sun), 6.0);
    // The zenith is darker than the horizon below the sun, and the sky is bluer overhead than there.
    const CubeLevel level = readLevel(r.scene().environment().source(), 0);
    const glm::dvec3 zenith = level.texel(2, level.size / 2, level.size / 2);
    EXPECT_GT(zenith.z / zenith.x, 1.2) << "blue over red at the zenith";
    // Move the sun (as the inspector does): the next frame rebuilds the sky around the new direction.
    editLight(r, 0, [&](describe::Light& l) { l.direction = glm::vec3(0.5f, -0.5f, -0.70710678f); });
    r.render({64, 36});
    EXPECT_EQ(r.scene().environment().builds(), builds + 1);
    EXPECT_LT(degreesBetween(brightestDirection(readLevel(r.scene().environment().source(), 0)), -glm::dvec3(r.scene().desc().lights[0].direction)), 6.0);
    // A frame with nothing changed builds nothing.
    r.render({64, 36});
    EXPECT_EQ(r.scene().environment().builds(), builds + 1);
}

// Height fog (environment.fog, shaders/include/tessera/fog.glsl) against the extinction integrated numerically along
// each pixel's ray on the CPU, in its hard cases: rays grazing a floor out to 200 m where the density changes
// fastest with height, and level rays (no rise: the closed form's 0/0). Each fogged floor pixel must be
// C T + I (1 - T), with C the same pixel without fog, T = exp(-integral of the density) and I the uniform
// environment's radiance times the fog's colour. Control: the same with the density taken uniform at the camera's
// height, which most pixels must reject.
TEST_F(Environment, HeightFogMatchesTheExtinctionIntegratedAlongEachRay) {
    const std::string scene = "tests/data/scenes/fog.scene.yaml";
    const int w = 160, h = 90;
    const std::vector<float> fogged = renderTargetFloat(scene, "hdr", w, h);
    const std::vector<float> clear = renderTargetFloat(scene, "hdr", w, h, [](render::Renderer& r) { r.frame().setSwitch("fog", false); }, 0.0f, true);
    ASSERT_EQ(fogged.size(), std::size_t(w * h * 4));
    ASSERT_EQ(clear.size(), fogged.size());
    const glm::dvec3 eye(0.0, 3.0, 0.0), inscatter = glm::dvec3(0.6, 0.7, 0.9) * glm::dvec3(1.0, 0.9, 0.8);
    const double density = 0.05, falloff = 4.0;
    const PixelRays rays(eye, {0.0, 2.4, -10.0}, 50.0, w, h, 0.5, 500.0);
    auto transmittance = [&](const glm::dvec3& P, bool heightFalloff) {
        const int steps = 4000;
        const double length = glm::length(P - eye);
        double tau = 0.0;
        for (int i = 0; i < steps; ++i) {
            const double y = eye.y + (P.y - eye.y) * (i + 0.5) / steps;
            tau += density * std::exp(-(heightFalloff ? y : eye.y) / falloff) * length / steps;
        }
        return std::exp(-tau);
    };
    int compared = 0, wrong = 0, wrongIfUniform = 0, grazing = 0, onTheBox = 0;
    double worst = 0.0, thinnest = 1.0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            // The box (centre (0.8, 2.2, -2), half size 0.3) in front of the floor: its pixels are fogged at its
            // distance; its silhouette's pixels mix two depths and are left out.
            const glm::dvec3 d = rays.direction(x, y);
            auto hitBox = [&](double half, double& t) {
                double near = 0.0, far = 1e9;
                for (int a = 0; a < 3; ++a) {
                    const double centre = glm::dvec3(0.8, 2.2, -2.0)[a];
                    const double t0 = (centre - half - eye[a]) / d[a], t1 = (centre + half - eye[a]) / d[a];
                    near = std::max(near, std::min(t0, t1));
                    far = std::min(far, std::max(t0, t1));
                }
                t = near;
                return near <= far;
            };
            double tBox = 0.0;
            const bool onBox = hitBox(0.28, tBox);
            if (!onBox && hitBox(0.32, tBox)) continue;
            glm::dvec3 P;
            if (onBox) {
                P = eye + d * tBox;
                ++onTheBox;
            } else if (!rays.hitPlane(x, y, {0, 1, 0}, 0.0, P) || glm::length(P - eye) > 190.0) {
                continue;
            }
            const double T = transmittance(P, true), uniformT = transmittance(P, false);
            const std::size_t i = std::size_t(y * w + x) * 4;
            double error = 0.0, errorIfUniform = 0.0;
            for (int c = 0; c < 3; ++c) {
                const double want = clear[i + c] * T + inscatter[c] * (1.0 - T);
                error = std::max(error, std::abs(fogged[i + c] - want));
                errorIfUniform = std::max(errorIfUniform, std::abs(fogged[i + c] - (clear[i + c] * uniformT + inscatter[c] * (1.0 - uniformT))));
            }
            ++compared;
            grazing += !onBox && std::abs(d.y) < std::sin(5.0 * kPi / 180.0);
            thinnest = std::min(thinnest, T);
            worst = std::max(worst, error);
            wrong += error > 2e-3;
            wrongIfUniform += errorIfUniform > 2e-3;
        }
    std::printf("height fog: %d pixels (%d of the box 2 m away, %d within 5 degrees of grazing, transmittance down to %.3f), worst error %.5f, "
                "%d wrong; uniform density would make %d wrong\n",
                compared, onTheBox, grazing, thinnest, worst, wrong, wrongIfUniform);
    EXPECT_GT(compared, 3000);
    EXPECT_GT(grazing, 500);
    EXPECT_GT(onTheBox, 100);
    EXPECT_LT(thinnest, 0.2) << "the far floor must be deep in the fog";
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(wrongIfUniform, compared / 2);
    // Where nothing was drawn the fog adds nothing (the sky there is what it fades into).
    EXPECT_EQ(fogged[(std::size_t(2) * w + 3) * 4], clear[(std::size_t(2) * w + 3) * 4]);
}

TEST_F(Environment, ABrokenImageIsAPositionedLoadError) {
    const std::filesystem::path folder = std::filesystem::path(::testing::TempDir()) / "tessera_environment_broken";
    std::filesystem::create_directories(folder);
    // Narrow scanlines are stored flat (4 bytes a pixel): 300 bytes end in the 19th of 64.
    std::ofstream(folder / "broken.hdr", std::ios::binary) << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 64 +X 4\n" << std::string(300, '\x40');
    const std::string scene = (folder / "broken.scene.yaml").string();
    std::ofstream(scene) << "schema: scene/1\npipeline: data/pipelines/forward.pipeline.yaml\nenvironment:\n  image: '" << (folder / "broken.hdr").string() << "'\n";
    auto renderer = render::Renderer::create(library(), state(), scene, logger());
    ASSERT_FALSE(renderer);
    const std::string text = renderer.diagnostics().str();
    EXPECT_NE(text.find("broken.scene.yaml:4:10"), std::string::npos) << text;
    EXPECT_NE(text.find("the data ends at scanline 19 of 64 (truncated file)"), std::string::npos) << text;
}

}  // namespace
}  // namespace tessera::testing
