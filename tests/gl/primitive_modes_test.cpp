// glTF points and lines (modes 0-3: POINTS, LINES, LINE_LOOP, LINE_STRIP) in Khronos's Mesh_PrimitiveMode samples
// (Debian's assimp-testmodels): the file's positions, read here with the test's own reader (gltf_spec.hpp) and projected
// on the CPU, say where the lit pixels are. The primitives have no normals and no material: glTF's default material,
// drawn unlit (white). Each pixel a segment or point covers must be lit, each pixel more than 2 pixels from all of
// them must be background.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>

#include "gl_fixture.hpp"
#include "gltf_spec.hpp"

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kW = 120, kH = 120;

class PrimitiveModes : public GlTest {};

TEST_F(PrimitiveModes, PointsAndLinesAreDrawnWhereTheFileSays) {
    const fs::path folder = fs::path(::testing::TempDir()) / "tessera_primitive_modes";
    fs::create_directories(folder);
    const glm::dmat4 viewProjection =
        glm::perspective(glm::radians(40.0), double(kW) / kH, 0.1, 100.0) * glm::lookAt(glm::dvec3(0, 0, 2), glm::dvec3(0), glm::dvec3(0, 1, 0));
    for (int mode = 0; mode <= 3; ++mode) {
        const std::string file = "/usr/share/assimp/models/glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_0" + std::to_string(mode) + ".gltf";
        ASSERT_TRUE(fs::exists(file)) << file << " is missing: install Debian's assimp-testmodels (scripts/setup.sh does)";
        const test::GltfSpec spec(file);
        const nlohmann::json& primitive = spec.doc["meshes"][0]["primitives"][0];
        ASSERT_EQ(primitive.value("mode", 4), mode);
        const std::vector<double> p = spec.floats(primitive["attributes"]["POSITION"].get<int>());
        std::vector<glm::dvec2> screen;
        for (std::size_t i = 0; i + 2 < p.size(); i += 3) {
            const glm::dvec4 c = viewProjection * glm::dvec4(p[i], p[i + 1], p[i + 2], 1.0);
            screen.push_back({(c.x / c.w * 0.5 + 0.5) * kW, (0.5 - c.y / c.w * 0.5) * kH});
        }
        // The segments as glTF defines each mode (points: each a segment of no length).
        std::vector<std::pair<glm::dvec2, glm::dvec2>> segments;
        const std::size_t n = screen.size();
        if (mode == 0) for (const glm::dvec2& s : screen) segments.push_back({s, s});
        if (mode == 1) for (std::size_t i = 0; i + 1 < n; i += 2) segments.push_back({screen[i], screen[i + 1]});
        if (mode == 2 || mode == 3)
            for (std::size_t i = 0; i + 1 < n; ++i) segments.push_back({screen[i], screen[i + 1]});
        if (mode == 2) segments.push_back({screen[n - 1], screen[0]});
        const fs::path scene = folder / ("mode" + std::to_string(mode) + ".scene.yaml");
        std::ofstream(scene) << "schema: scene/1\npipeline: tests/data/pipelines/hdr.pipeline.yaml\n"
                             << "camera: {position: [0, 0, 2], target: [0, 0, 0], fov: 40, near: 0.1, far: 100}\n"
                             << "ambient: [0, 0, 0]\nenvironment: {color: [0, 0, 0]}\nlights: []\n"
                             << "objects:\n  - name: asset\n    model: '" << file << "'\n";
        auto lib = freshLibrary();
        auto renderer = render::Renderer::create(*lib, state(), scene.string(), logger());
        ASSERT_TRUE(renderer) << renderer.diagnostics().str();
        EXPECT_EQ(renderer.diagnostics().str(), "") << "mode " << mode;
        (*renderer)->render({kW, kH, 0.0f});
        int w = 0, h = 0;
        const std::vector<float> pixels = (*renderer)->frame().readTargetFloat("hdr", w, h);
        ASSERT_EQ(w, kW);
        auto distance = [&](const glm::dvec2& q) {
            double best = 1e9;
            for (const auto& [a, b] : segments) {
                const glm::dvec2 ab = b - a;
                const double t = glm::dot(ab, ab) > 0.0 ? std::clamp(glm::dot(q - a, ab) / glm::dot(ab, ab), 0.0, 1.0) : 0.0;
                best = std::min(best, glm::length(q - (a + ab * t)));
            }
            return best;
        };
        int lit = 0, far = 0, onSegments = 0, missed = 0, stray = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                const double d = distance({x + 0.5, y + 0.5});
                const float* px = &pixels[std::size_t((y * kW + x) * 4)];
                const bool on = px[0] > 0.5f && px[1] > 0.5f && px[2] > 0.5f;  // white: the default material, unlit
                lit += on;
                if (d > 2.0) {
                    ++far;
                    if (on || px[0] > 1e-3f) ++stray;
                }
                // A line covers the pixel whose centre it passes within half a pixel (diamond-exit rule: at least
                // the pixels it crosses near their centre); a point covers the pixel it falls in.
                if (mode > 0 && d < 0.3) {
                    ++onSegments;
                    if (!on) ++missed;
                }
            }
        if (mode == 0) {
            for (const glm::dvec2& s : screen) {
                const int x = int(std::floor(s.x)), y = int(std::floor(s.y));
                if (x < 0 || y < 0 || x >= kW || y >= kH) continue;
                ++onSegments;
                if (pixels[std::size_t((y * kW + x) * 4)] < 0.5f) ++missed;
            }
        }
        std::printf("mode %d: %d lit pixels, %d on the file's primitives (%d not lit), %d far from them (%d not background)\n", mode, lit, onSegments,
                    missed, far, stray);
        EXPECT_GT(onSegments, 100) << "mode " << mode;
        EXPECT_LE(missed, onSegments / 50) << "mode " << mode;
        EXPECT_EQ(stray, 0) << "mode " << mode;
    }
}

}  // namespace
}  // namespace tessera::testing
