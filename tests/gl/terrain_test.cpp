// Terrain and ocean: crack-free tessellation, heightmap normals on a known ramp, Gerstner on the GPU
// against the CPU reference.
#include <filesystem>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>

#include "tessera/effect/glsl_preprocessor.hpp"
#include "tessera/geometry/procedural.hpp"

#include "gl_fixture.hpp"
#include "ray_caster.hpp"
#include "tessera/geometry/gerstner.hpp"
#include "tessera/core/text.hpp"
#include <cstring>

namespace tessera::testing {
namespace {

class Terrain : public GlTest {};

struct GlTestAccess : GlTest {
    static const Logger& logger() { return GlTest::logger(); }
    static gl::StateTracker& state() { return GlTest::state(); }
    static std::unique_ptr<effect::Library> freshLibrary() { return GlTest::freshLibrary(); }
};

bool isBackground(const asset::ImageData& img, int x, int y) {
    const std::uint8_t* p = &img.bytes[static_cast<std::size_t>((y * img.width + x) * 4)];
    return p[0] == 255 && p[1] == 0 && p[2] == 255;
}

// A background pixel with terrain on both sides (horizontally or vertically, within 3 pixels) is a hole
// inside the silhouette: a crack between patches.
int countCracks(const asset::ImageData& img) {
    int cracks = 0;
    for (int y = 3; y < img.height - 3; ++y)
        for (int x = 3; x < img.width - 3; ++x) {
            if (!isBackground(img, x, y)) continue;
            auto terrainWithin = [&](int dx, int dy) {
                for (int k = 1; k <= 3; ++k)
                    if (!isBackground(img, x + dx * k, y + dy * k)) return true;
                return false;
            };
            if ((terrainWithin(-1, 0) && terrainWithin(1, 0) && terrainWithin(0, -1) && terrainWithin(0, 1))) ++cracks;
        }
    return cracks;
}

TEST_F(Terrain, NoCracksBetweenPatchesFromSeveralCameras) {
    const glm::vec3 cameras[] = {{30, 25, 40}, {-45, 12, 10}, {5, 60, 5}, {0, 8, 48}, {50, 30, -50}};
    int view = 0;
    for (const glm::vec3& eye : cameras) {
        for (int mode = 0; mode < 2; ++mode) {
            const asset::ImageData image = renderScene("tests/data/scenes/crack_terrain.scene.yaml", 320, 180, 0.0f, [&](render::Renderer& r) {
                editCamera(r, [&](describe::Camera& c) { c.position = eye; });
                ASSERT_TRUE(r.scene().objects()[0].material->set("tessMode", {float(mode)}));
            });
            ASSERT_EQ(image.width, 320);
            const int cracks = countCracks(image);
            if (cracks) writeArtifact(image, "cracks_view" + std::to_string(view) + "_mode" + std::to_string(mode));
            EXPECT_EQ(cracks, 0) << "camera " << view << " mode " << mode;
        }
        ++view;
    }
}

// The same on the ocean: a grid of growing cells, waves at two times, both tessellation modes, and the distance
// fade of the displacement (a function of the point alone, so both patches of an edge move it alike).
TEST_F(Terrain, NoCracksInTheOceanOnAGrowingGrid) {
    const glm::vec3 cameras[] = {{30, 25, 40}, {5, 300, 5}, {-80, 6, 20}, {0, 60, 400}};
    int view = 0;
    for (const glm::vec3& eye : cameras) {
        for (int mode = 0; mode < 2; ++mode) {
            const float time = 1.3f * float(view + mode);
            const asset::ImageData image = renderScene("tests/data/scenes/crack_ocean.scene.yaml", 320, 180, time, [&](render::Renderer& r) {
                editCamera(r, [&](describe::Camera& c) { c.position = eye; });
                ASSERT_TRUE(r.scene().objects()[0].material->set("tessMode", {float(mode)}));
            });
            ASSERT_EQ(image.width, 320);
            int water = 0;
            for (int y = 0; y < image.height; ++y)
                for (int x = 0; x < image.width; ++x) water += isBackground(image, x, y) ? 0 : 1;
            EXPECT_GT(water, 320 * 180 / 4) << "camera " << view;
            const int cracks = countCracks(image);
            if (cracks) writeArtifact(image, "ocean_cracks_view" + std::to_string(view) + "_mode" + std::to_string(mode));
            EXPECT_EQ(cracks, 0) << "camera " << view << " mode " << mode;
        }
        ++view;
    }
}

TEST_F(Terrain, TerrainMatchesGolden) {
    const asset::ImageData image = renderScene("tests/data/scenes/crack_terrain.scene.yaml", 320, 180);
    writeArtifact(image, "terrain");
    expectMatchesGolden(image, "terrain");
    // Control: the camera 3 cm higher.
    expectRejectedByGolden(renderScene("tests/data/scenes/crack_terrain.scene.yaml", 320, 180, 0.0f,
                                       [](render::Renderer& r) { editCamera(r, [&](describe::Camera& c) { c.position.y += 0.03f; }); }, true),
                           "terrain");
}

TEST_F(Terrain, OceanMatchesGolden) {
    const asset::ImageData image = renderScene("tests/data/scenes/ocean_shore.scene.yaml", 320, 180, 2.5f);
    writeArtifact(image, "ocean");
    expectMatchesGolden(image, "ocean");
    // Control: 50 ms later the waves have moved.
    expectRejectedByGolden(renderScene("tests/data/scenes/ocean_shore.scene.yaml", 320, 180, 2.55f, {}, true), "ocean");
}

TEST_F(Terrain, SmoothingIsComputedOnceAndChangesTheSurface) {
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), "tests/data/scenes/crack_terrain.scene.yaml", logger());
    ASSERT_TRUE(renderer.ok()) << renderer.diagnostics().str();
    render::FrameSettings frame{160, 90};
    effect::Material& m = *(*renderer)->scene().objects()[0].material;
    ASSERT_TRUE(m.set("smoothing", {0.0f}));
    (*renderer)->render(frame);
    const asset::ImageData rough = (*renderer)->readOutput();
    const std::size_t texturesBefore = lib->textures().size();
    ASSERT_TRUE(m.set("smoothing", {1.0f}));
    ASSERT_TRUE(m.set("smoothRadius", {4.0f}));
    (*renderer)->render(frame);
    (*renderer)->render(frame);
    const asset::ImageData smooth = (*renderer)->readOutput();
    // The material loaded with radius 2 (cached); turning smoothing back on reuses it, radius 4 is computed once.
    EXPECT_EQ(lib->textures().size(), texturesBefore + 1);
    const tools::CompareResult r = tools::compareImages(rough, smooth, 3);
    EXPECT_FALSE(r.passes(0.999)) << "smoothing should change the picture: " << r.str();
}

std::vector<float> renderProbe(GlTest& test, effect::Library& lib, const std::string& scene, int w, int h, float time,
                               const std::function<void(render::Renderer&)>& tweak) {
    auto renderer = render::Renderer::create(lib, GlTestAccess::state(), scene, GlTestAccess::logger());
    EXPECT_TRUE(renderer.ok()) << renderer.diagnostics().str();
    if (!renderer) return {};
    tweak(**renderer);
    render::FrameSettings frame{w, h, time};
    (*renderer)->render(frame);
    int rw = 0, rh = 0;
    (void)test;
    return (*renderer)->frame().readTargetFloat("hdr", rw, rh);
}

// `offWaves`: the second wave's direction zeroed and the count raised past the waves given (zero slots). Those
// waves are off on both sides (issue #20: the division by a zero wavelength turned the ocean black).
// `fade`: the effect's default distance fade of the displacement, against the same fade on the CPU (each wave's
// amplitude times 1 - smoothstep(fade.x, fade.y, distance / wavelength)); off, the formulas alone.
// The Jacobian (debug view 4) is checked against central differences of the CPU position: an answer that
// shares no code with the shader's analytic derivative.
void compareGerstner(GlTest& test, bool offWaves, bool fade) {
    const int w = 96, h = 96;
    const float time = 1.75f;
    std::vector<float> views[5];
    std::vector<float> waves, shapes, waveFade;
    int count = 0;
    for (int view = 1; view <= 4; ++view) {
        auto lib = GlTestAccess::freshLibrary();
        views[view] = renderProbe(test, *lib, "tests/data/scenes/ocean_probe.scene.yaml", w, h, time, [&](render::Renderer& r) {
            effect::Material& m = *r.scene().objects()[0].material;
            ASSERT_TRUE(m.set("debugView", {float(view)}));
            if (offWaves) {
                std::vector<float> edited = m.value("waves");
                edited[4] = edited[5] = 0.0f;
                ASSERT_TRUE(m.set("waves", edited));
                ASSERT_TRUE(m.set("waveCount", {7.0f}));
            }
            if (!fade) {
                ASSERT_TRUE(m.set("waveFade", {0.0f, 0.0f}));
            }
            waves = m.value("waves");
            shapes = m.value("waveShapes");
            waveFade = m.value("waveFade");
            count = static_cast<int>(m.value("waveCount")[0]);
        });
        ASSERT_EQ(views[view].size(), std::size_t(w * h * 4));
    }
    const auto cpuWaves = geometry::gerstnerWaves(waves, shapes, count);
    ASSERT_EQ(cpuWaves.size(), offWaves ? 4u : 5u);
    const glm::dvec3 eye(0.0, 30.0, 0.01);  // tests/data/scenes/ocean_probe.scene.yaml
    auto smoothstep = [](double a, double b, double x) {
        const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
        return t * t * (3.0 - 2.0 * t);
    };
    int compared = 0, faded = 0;
    double worstPosition = 0.0, worstNormal = 0.0, worstJacobian = 0.0, lowestJacobian = 1.0;
    for (int p = 0; p < w * h; ++p) {
        if (views[1][std::size_t(p * 4 + 3)] != 1.0f) continue;  // no water at this pixel
        const glm::dvec2 grid(views[1][std::size_t(p * 4)], views[1][std::size_t(p * 4 + 2)]);
        const glm::dvec3 gpuP(views[2][std::size_t(p * 4)], views[2][std::size_t(p * 4 + 1)], views[2][std::size_t(p * 4 + 2)]);
        const glm::dvec3 gpuN(views[3][std::size_t(p * 4)], views[3][std::size_t(p * 4 + 1)], views[3][std::size_t(p * 4 + 2)]);
        const double gpuJ = views[4][std::size_t(p * 4)];
        auto displacing = cpuWaves;
        if (fade) {
            const double distance = glm::length(glm::dvec3(grid.x, 0.0, grid.y) - eye);
            for (auto& wave : displacing) wave.amplitude *= float(1.0 - smoothstep(waveFade[0], waveFade[1], distance / wave.wavelength));
            if (displacing != cpuWaves) ++faded;
        }
        const glm::dvec3 cpuP = geometry::gerstnerPosition(displacing, grid, time);
        const glm::dvec3 cpuN = geometry::gerstnerNormal(cpuWaves, grid, time);
        const double e = 1e-4;
        const glm::dvec3 ddx = (geometry::gerstnerPosition(cpuWaves, grid + glm::dvec2(e, 0), time) - geometry::gerstnerPosition(cpuWaves, grid - glm::dvec2(e, 0), time)) / (2 * e);
        const glm::dvec3 ddz = (geometry::gerstnerPosition(cpuWaves, grid + glm::dvec2(0, e), time) - geometry::gerstnerPosition(cpuWaves, grid - glm::dvec2(0, e), time)) / (2 * e);
        const double cpuJ = ddx.x * ddz.z - ddx.z * ddz.x;
        worstPosition = std::max(worstPosition, glm::length(gpuP - cpuP));
        worstNormal = std::max(worstNormal, glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(gpuN), cpuN), -1.0, 1.0))));
        worstJacobian = std::max(worstJacobian, std::abs(gpuJ - cpuJ));
        lowestJacobian = std::min(lowestJacobian, cpuJ);
        ++compared;
    }
    std::printf("Gerstner GPU vs CPU%s%s: %d pixels (%d with faded waves), worst position error %.2e m, worst normal error %.4f deg, worst Jacobian "
                "error %.2e (lowest Jacobian %.3f)\n",
                offWaves ? " (waves off)" : "", fade ? " (distance fade)" : "", compared, faded, worstPosition, worstNormal, worstJacobian, lowestJacobian);
    EXPECT_GT(compared, 4000);
    if (fade) {
        EXPECT_GT(faded, compared / 2);
    }  // the probe's camera is 30 m up: the short waves fade over most of the view
    EXPECT_LT(worstPosition, 2e-4);   // single precision sin/cos of arguments up to ~20 rad
    EXPECT_LT(worstNormal, 0.05);
    EXPECT_LT(worstJacobian, 1e-4);
    EXPECT_LT(lowestJacobian, 0.9);  // the waves do bunch: the comparison covers the range where foam starts
}

TEST_F(Terrain, GerstnerOnTheGpuMatchesTheCpuReference) { compareGerstner(*this, false, false); }

TEST_F(Terrain, WavesWithNoDirectionOrLengthAreOffOnTheGpuAsOnTheCpu) { compareGerstner(*this, true, false); }

TEST_F(Terrain, DisplacementFadesWithDistanceAsDocumented) { compareGerstner(*this, false, true); }

// Still water under a uniform environment L: each pixel whose ray meets the plane y = 0 must be Schlick's
// Fresnel of its own angle, F = 0.02 + 0.98 (1 - cos)^5, times L (a mirror: the reflected ray sees L whatever its
// direction), from a CPU ray cast per pixel. The camera is 2 m up, so the rows near the horizon are the hardest
// case (cos -> 0, F rising steeply), and its far plane is at 20 m: water past it is drawn only through the effect's
// depth clamp and the patches there must not be culled by the far plane. Every pixel above the horizon stays empty.
TEST_F(Terrain, StillWaterReflectsItsFresnelShareOfTheEnvironmentToTheHorizon) {
    const int w = 160, h = 90;
    auto lib = freshLibrary();
    const std::string scenePath = "tests/data/scenes/ocean_fresnel.scene.yaml";
    const auto hdr = renderProbe(*this, *lib, scenePath, w, h, 0.0f, [](render::Renderer&) {});
    ASSERT_EQ(hdr.size(), std::size_t(w * h * 4));
    auto scene = describe::loadScene(scenePath, roots());
    ASSERT_TRUE(scene.ok()) << scene.diagnostics().str();
    const describe::Camera& cam = scene->camera;
    const glm::dvec3 environment = glm::dvec3(scene->environment.color) * double(scene->environment.intensity);
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(cam.projection(float(w) / float(h))) * glm::dmat4(cam.view()));
    int water = 0, wrong = 0, beyondFar = 0, grazing = 0, sky = 0, skyWrong = 0;
    double worst = 0.0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::dvec3 origin, direction;
            pixelRay(inverse, x + 0.5, y + 0.5, w, h, origin, direction);
            const float* px = &hdr[std::size_t((y * w + x) * 4)];
            if (direction.y >= 0.0) {
                ++sky;
                skyWrong += (px[0] != 0.0f || px[3] != 0.0f) ? 1 : 0;
                continue;
            }
            const double distance = -origin.y / direction.y;
            if (distance > 7900.0) continue;  // past the grid's edge (8 km out): less than a pixel from the horizon here
            const double cosine = -direction.y;
            const double fresnel = 0.02 + 0.98 * std::pow(1.0 - cosine, 5.0);
            bool bad = false;
            for (int c = 0; c < 3; ++c) {
                const double expected = fresnel * environment[c];
                const double error = std::abs(px[c] - expected);
                worst = std::max(worst, error / std::max(expected, 1e-3));
                bad = bad || error > 0.003 + 0.01 * expected;
            }
            wrong += bad ? 1 : 0;
            ++water;
            beyondFar += distance > 20.0 ? 1 : 0;
            grazing += cosine < 0.05 ? 1 : 0;
        }
    std::printf("still water: %d pixels of water (%d past the far plane, %d within 3 degrees of grazing), %d wrong, worst relative error %.4f; "
                "%d sky pixels, %d not empty\n",
                water, beyondFar, grazing, wrong, worst, sky, skyWrong);
    EXPECT_GT(water, w * h / 3);
    EXPECT_GT(beyondFar, w * 4);  // rows of water past the far plane
    EXPECT_GT(grazing, w * 4);
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(sky, w * h / 4);
    EXPECT_EQ(skyWrong, 0);
}

TEST_F(Terrain, HeightmapNormalsOnAKnownRamp) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "tessera_ramp";
    fs::create_directories(dir);
    writeHeightmap((dir / "ramp.png").string(), 64, [](double u, double v) { return (u + v) * 0.5; });
    std::ofstream(dir / "ramp.material.yaml") << "schema: material/1\neffect: data/effects/terrain.effect.yaml\nparameters:\n  amplitude: 4.0\n"
                                                 "  terrainSize: [32.0, 32.0]\n  debugView: 1\n  tessDistances: [1.0, 2.0, 4.0, 4.0]\n  heightMap: "
                                              << (dir / "ramp.png").string() << "\n";
    std::string scene = *readTextFile("tests/data/scenes/ramp.scene.yaml");
    scene.replace(scene.find("data/materials/first_ground.material.yaml"), 41, (dir / "ramp.material.yaml").string());
    std::ofstream(dir / "ramp.scene.yaml") << scene;
    auto lib = freshLibrary();
    const auto normals = renderProbe(*this, *lib, (dir / "ramp.scene.yaml").string(), 64, 64, 0.0f, [](render::Renderer&) {});
    ASSERT_EQ(normals.size(), std::size_t(64 * 64 * 4));
    // height = (u + v - 1) * 4 over 32 m: dh/dx = 4/32, and +V runs towards -z so dh/dz = -4/32.
    const glm::dvec3 expected = glm::normalize(glm::dvec3(-0.125, 1.0, 0.125));
    int checked = 0;
    for (int y = 24; y < 40; ++y)
        for (int x = 24; x < 40; ++x) {
            const std::size_t i = std::size_t((y * 64 + x) * 4);
            const glm::dvec3 n(normals[i], normals[i + 1], normals[i + 2]);
            EXPECT_NEAR(n.x, expected.x, 0.01) << x << "," << y;
            EXPECT_NEAR(n.y, expected.y, 0.01) << x << "," << y;
            EXPECT_NEAR(n.z, expected.z, 0.01) << x << "," << y;
            ++checked;
        }
    EXPECT_EQ(checked, 256);
}

// Detail by slope: ramps of known gradient (the heightmap written here), the rock weight the fragment stage
// writes (debug view 2) against the documented rule, 1 - smoothstep(rockSlope.y, rockSlope.x, N.y), with N.y of the
// ramp's analytic normal; and the detail's distance fade against 1 - smoothstep(detailFade.x, detailFade.y, d).
TEST_F(Terrain, DetailTakesRockOnSteepSlopesAsDocumented) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "tessera_detail_ramp";
    fs::create_directories(dir);
    writeHeightmap((dir / "ramp.png").string(), 64, [](double u, double v) { return (u + v) * 0.5; });
    std::string scene = *readTextFile("tests/data/scenes/ramp.scene.yaml");
    scene.replace(scene.find("data/materials/first_ground.material.yaml"), 41, (dir / "ramp.material.yaml").string());
    std::ofstream(dir / "ramp.scene.yaml") << scene;
    int checked = 0;
    for (const double amplitude : {4.0, 16.0, 19.0, 24.0}) {
        std::ofstream(dir / "ramp.material.yaml") << "schema: material/1\neffect: data/effects/terrain.effect.yaml\nparameters:\n  amplitude: " << amplitude
                                                  << "\n  terrainSize: [32.0, 32.0]\n  debugView: 2\n  tessDistances: [1.0, 2.0, 4.0, 4.0]\n  heightMap: "
                                                  << (dir / "ramp.png").string() << "\n";
        auto lib = freshLibrary();
        const auto view = renderProbe(*this, *lib, (dir / "ramp.scene.yaml").string(), 64, 64, 0.0f, [](render::Renderer&) {});
        ASSERT_EQ(view.size(), std::size_t(64 * 64 * 4));
        // height = (u + v - 1) * amplitude over 32 m: |dh/dx| = |dh/dz| = amplitude / 32.
        const double g = amplitude / 32.0, ny = 1.0 / std::sqrt(1.0 + 2.0 * g * g);
        auto smoothstep = [](double a, double b, double x) {
            const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
            return t * t * (3.0 - 2.0 * t);
        };
        const double rock = 1.0 - smoothstep(0.7, 0.85, ny);  // the effect's default rockSlope
        for (int y = 24; y < 40; ++y)
            for (int x = 24; x < 40; ++x) {
                EXPECT_NEAR(view[std::size_t((y * 64 + x) * 4)], rock, 0.02) << "amplitude " << amplitude << " at " << x << "," << y;
                ++checked;
            }
        std::printf("ramp of gradient %.3f (N.y %.3f): rock weight %.3f expected %.3f\n", g, ny, view[std::size_t((32 * 64 + 32) * 4)], rock);
        // The centre of the view is the ramp's centre, at height 0, 30 m below the camera.
        EXPECT_NEAR(view[std::size_t((32 * 64 + 32) * 4 + 2)], 1.0 - smoothstep(20.0, 60.0, 30.0), 0.02) << "the detail's fade";
    }
    EXPECT_EQ(checked, 4 * 256);
}

// Detail by height: the sand (and its ripples) follows the height map's own shore, sandLevel in the map's values, not
// metres: on a ramp h = 0.3 + 0.4 u (the heightmap written here) at two amplitudes and an offset, the sand weight the
// fragment stage writes (debug view 2's G) against 1 - smoothstep(0.5, 0.54, h) at each pixel's u, which the camera's
// projection gives. In metres (the rule before, sand from 1 m down to 0.4 m) the grass of the first scene took the sand's
// stripes: the island's colour map turns green at h = 0.52, 0.06 m above its zero.
TEST_F(Terrain, DetailTakesSandBelowTheHeightMapsShoreWhateverTheAmplitude) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "tessera_sand_ramp";
    fs::create_directories(dir);
    auto level = [](double u) { return 0.3 + 0.4 * u; };
    writeHeightmap((dir / "ramp.png").string(), 256, [&](double u, double) { return level(u); });
    std::string scene = *readTextFile("tests/data/scenes/ramp.scene.yaml");
    scene.replace(scene.find("data/materials/first_ground.material.yaml"), 41, (dir / "ramp.material.yaml").string());
    std::ofstream(dir / "ramp.scene.yaml") << scene;
    auto smoothstep = [](double a, double b, double x) {
        const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
        return t * t * (3.0 - 2.0 * t);
    };
    const int size = 96;
    const double halfWidth = 30.0 * std::tan(glm::radians(30.0));  // the camera 30 m above the centre, fov 60, square view
    for (const auto& [amplitude, offset] : {std::pair{1.5, 0.0}, std::pair{6.0, 0.0}, std::pair{6.0, -2.0}}) {
        std::ofstream(dir / "ramp.material.yaml") << "schema: material/1\neffect: data/effects/terrain.effect.yaml\nparameters:\n  amplitude: " << amplitude
                                                  << "\n  heightOffset: " << offset << "\n  terrainSize: [32.0, 32.0]\n  debugView: 2\n  tessDistances: [1.0, 2.0, 4.0, 4.0]\n"
                                                  << "  heightMap: " << (dir / "ramp.png").string() << "\n";
        auto lib = freshLibrary();
        const auto view = renderProbe(*this, *lib, (dir / "ramp.scene.yaml").string(), size, size, 0.0f, [](render::Renderer&) {});
        ASSERT_EQ(view.size(), std::size_t(size * size * 4));
        int sand = 0, grass = 0, checked = 0;
        for (int x = 4; x < size - 4; ++x) {
            // Pixel column x looks at world x (the slope is gentle: the displacement moves it by a few millimetres).
            const double worldX = ((x + 0.5) / size * 2.0 - 1.0) * halfWidth, u = worldX / 32.0 + 0.5;
            if (u < 0.08 || u > 0.92) continue;  // near the terrain's edges, which the displacement moves in or out of view
            const double want = 1.0 - smoothstep(0.5, 0.54, level(u));
            const double got = view[std::size_t((size / 2 * size + x) * 4 + 1)];
            EXPECT_NEAR(got, want, 0.05) << "amplitude " << amplitude << " offset " << offset << " at u " << u;
            sand += want > 0.99, grass += want < 0.01, ++checked;
        }
        std::printf("sand on a ramp, amplitude %.1f offset %.1f: %d columns (%d sand, %d grass)\n", amplitude, offset, checked, sand, grass);
        EXPECT_GT(sand, 10);
        EXPECT_GT(grass, 10);
    }
}

TEST_F(Terrain, SharedEdgesGetIdenticalFactorsWithinBoundsAndCulledPatchesAreFlagged) {
    describe::VariantDesc variant;
    variant.stages[static_cast<std::size_t>(describe::Stage::Compute)] = describe::StageRef{"tests/data/shaders/tess_factors.comp", {}};
    auto program = effect::buildProgram(variant, roots(), {{}, false, "tess factors"}, {});
    ASSERT_TRUE(program.ok()) << program.diagnostics().str();
    const glm::ivec2 cells(12, 12);
    const asset::MeshData grid = geometry::makePatchGrid({96.0f, 96.0f}, cells);
    std::vector<glm::vec4> corners;
    for (std::uint32_t index : grid.indices) corners.emplace_back(grid.vertices[index].position, 1.0f);
    const std::size_t patches = corners.size() / 4;
    gl::Buffer in("corners", corners.size() * sizeof(glm::vec4), corners.data());
    gl::Buffer factors("factors", patches * sizeof(glm::vec4));
    gl::Buffer culled("culled", patches * sizeof(int));
    render::FrameBlock frame;
    const glm::vec3 eye(10.0f, 12.0f, 30.0f);
    const glm::mat4 view = glm::lookAt(eye, glm::vec3(0.0f, 0.0f, 20.0f), glm::vec3(0, 1, 0));
    frame.projection = glm::perspective(glm::radians(60.0f), 16.0f / 9.0f, 0.1f, 500.0f);
    frame.cameraViewProjection = frame.viewProjection = frame.projection * view;
    frame.cameraPosition = glm::vec4(eye, 0.0f);
    frame.cameraViewport = frame.viewport = {320.0f, 180.0f, 1.0f / 320.0f, 1.0f / 180.0f};
    gl::Buffer frameBuffer("frame", sizeof frame, &frame);
    glBindBufferBase(GL_UNIFORM_BUFFER, effect::block::kFrame, frameBuffer.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, in.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, factors.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, culled.id());
    const GLuint id = program->program.id();
    for (int mode = 0; mode < 2; ++mode) {
        glProgramUniform1i(id, glGetUniformLocation(id, "tessera_mode"), mode);
        glProgramUniform4f(id, glGetUniformLocation(id, "tessera_distances"), 5.0f, 60.0f, 1.0f, 32.0f);
        glProgramUniform1f(id, glGetUniformLocation(id, "tessera_targetPixels"), 8.0f);
        glProgramUniform1f(id, glGetUniformLocation(id, "tessera_displacement"), 6.0f);
        glUseProgram(id);
        glDispatchCompute(static_cast<GLuint>(patches), 1, 1);
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        std::vector<glm::vec4> f(patches);
        std::vector<int> c(patches);
        glGetNamedBufferSubData(factors.id(), 0, static_cast<GLsizeiptr>(patches * sizeof(glm::vec4)), f.data());
        glGetNamedBufferSubData(culled.id(), 0, static_cast<GLsizeiptr>(patches * sizeof(int)), c.data());
        auto at = [&](int x, int z) { return std::size_t(z * cells.x + x); };
        int shared = 0, inView = 0, outOfView = 0;
        float lowest = 1e9f, highest = -1e9f;
        for (int z = 0; z < cells.y; ++z)
            for (int x = 0; x < cells.x; ++x) {
                const glm::vec4 e = f[at(x, z)];
                for (int k = 0; k < 4; ++k) {
                    lowest = std::min(lowest, e[k]);
                    highest = std::max(highest, e[k]);
                }
                // Right neighbour's u=0 edge is this patch's u=1 edge; the next row's v=0 edge is this v=1 edge.
                if (x + 1 < cells.x) {
                    EXPECT_EQ(e[2], f[at(x + 1, z)][0]) << "mode " << mode << " patch " << x << "," << z;
                    ++shared;
                }
                if (z + 1 < cells.y) {
                    EXPECT_EQ(e[3], f[at(x, z + 1)][1]) << "mode " << mode << " patch " << x << "," << z;
                    ++shared;
                }
                (c[at(x, z)] ? outOfView : inView)++;
            }
        EXPECT_EQ(shared, 2 * 11 * 12);
        EXPECT_GE(lowest, 1.0f);
        EXPECT_LE(highest, 32.0f);
        EXPECT_GT(highest, lowest) << "factors should vary with distance / size";
        // The camera looks at the near edge of the grid from outside it: patches behind it are culled.
        EXPECT_GT(outOfView, 20) << "mode " << mode;
        EXPECT_GT(inView, 10) << "mode " << mode;
        // A culled patch really is outside: its centre projects outside the view or behind the camera.
        for (std::size_t i = 0; i < patches; ++i) {
            if (!c[i]) continue;
            const glm::vec3 center = (glm::vec3(corners[i * 4]) + glm::vec3(corners[i * 4 + 2])) * 0.5f;
            const glm::vec4 clip = frame.viewProjection * glm::vec4(center, 1.0f);
            EXPECT_TRUE(clip.w < 0.0f || std::abs(clip.x) > clip.w || std::abs(clip.y) > clip.w) << "patch " << i;
        }
    }
    glUseProgram(0);
}

}  // namespace
}  // namespace tessera::testing
