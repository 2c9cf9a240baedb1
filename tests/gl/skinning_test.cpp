// Skinned glTF drawn by the engine against the spec's pose computed independently (tests/common/gltf_spec.hpp, in
// double precision from the document): each pixel's world position where the renderer put the surface, the
// silhouette against a CPU ray cast of the posed triangles, and the culling bounds against every posed vertex.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "gl_fixture.hpp"
#include "gltf_spec.hpp"
#include "pixel_rays.hpp"

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 200, kHeight = 150;
const glm::dvec3 kEye(2.6, 1.6, 3.4), kTarget(0.0, 1.0, 0.5);
constexpr double kFov = 38.0;

std::string columnScene(const std::string& material) {
    const fs::path folder = fs::path(::testing::TempDir()) / "tessera_skinning";
    fs::create_directories(folder);
    const fs::path path = folder / "column.scene.yaml";
    std::ofstream out(path);
    out << "schema: scene/1\npipeline: tests/data/pipelines/hdr.pipeline.yaml\n"
        << "camera: {position: [" << kEye.x << ", " << kEye.y << ", " << kEye.z << "], target: [" << kTarget.x << ", " << kTarget.y << ", " << kTarget.z
        << "], fov: " << kFov << ", far: 200}\n"
        << "ambient: [0, 0, 0]\nenvironment: {color: [0.2, 0.2, 0.2]}\nlights: []\n"
        << "objects:\n  - name: column\n    model:\n      file: data/models/skinned_column.gltf\n";
    if (!material.empty()) out << "      materials: {Clay: " << material << "}\n";
    return path.string();
}

// The nearest hit of the pixel's ray with the posed triangles (Moller-Trumbore), or false.
bool castRay(const glm::dvec3& origin, const glm::dvec3& dir, const std::vector<glm::dvec3>& p, const std::vector<int>& indices, glm::dvec3& hit) {
    double best = 1e30;
    for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
        const glm::dvec3 a = p[static_cast<std::size_t>(indices[i])], b = p[static_cast<std::size_t>(indices[i + 1])], c = p[static_cast<std::size_t>(indices[i + 2])];
        const glm::dvec3 e1 = b - a, e2 = c - a, q = glm::cross(dir, e2);
        const double det = glm::dot(e1, q);
        if (std::abs(det) < 1e-14) continue;
        const glm::dvec3 s = origin - a;
        const double u = glm::dot(s, q) / det;
        const glm::dvec3 r = glm::cross(s, e1);
        const double v = glm::dot(dir, r) / det;
        const double t = glm::dot(e2, r) / det;
        if (u < 0 || v < 0 || u + v > 1 || t <= 0 || t >= best) continue;
        best = t;
    }
    if (best >= 1e30) return false;
    hit = origin + dir * best;
    return true;
}

struct Comparison {
    double iou = 0.0;
    double worstInside = 0.0;  // metres, over pixels covered in both with every neighbour covered in both
    int covered = 0;
};

Comparison compare(const std::vector<float>& pixels, const std::vector<glm::dvec3>& posed, const std::vector<int>& indices) {
    const PixelRays rays(kEye, kTarget, kFov, kWidth, kHeight, 0.1, 200.0);
    std::vector<char> cpu(kWidth * kHeight, 0), gpu(kWidth * kHeight, 0);
    std::vector<glm::dvec3> hits(kWidth * kHeight);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const int i = y * kWidth + x;
            cpu[static_cast<std::size_t>(i)] = castRay(rays.eye, rays.direction(x, y), posed, indices, hits[static_cast<std::size_t>(i)]);
            gpu[static_cast<std::size_t>(i)] = pixels[static_cast<std::size_t>(i) * 4 + 3] > 0.5f;
        }
    Comparison out;
    int both = 0, either = 0;
    for (int i = 0; i < kWidth * kHeight; ++i) {
        both += cpu[static_cast<std::size_t>(i)] && gpu[static_cast<std::size_t>(i)];
        either += cpu[static_cast<std::size_t>(i)] || gpu[static_cast<std::size_t>(i)];
    }
    out.iou = either > 0 ? double(both) / either : 0.0;
    out.covered = both;
    for (int y = 1; y + 1 < kHeight; ++y)
        for (int x = 1; x + 1 < kWidth; ++x) {
            bool inside = true;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const auto j = static_cast<std::size_t>((y + dy) * kWidth + x + dx);
                    inside = inside && cpu[j] && gpu[j];
                }
            if (!inside) continue;
            const auto i = static_cast<std::size_t>(y * kWidth + x);
            const glm::dvec3 drawn(pixels[i * 4], pixels[i * 4 + 1], pixels[i * 4 + 2]);
            out.worstInside = std::max(out.worstInside, glm::length(drawn - hits[i]));
        }
    return out;
}

class Skinning : public GlTest {};

TEST_F(Skinning, TheDrawnSurfaceIsTheSpecsPoseAtEveryTime) {
    const test::GltfSpec spec("data/models/skinned_column.gltf");
    const int column = spec.nodeNamed("column");
    const std::vector<double> indexValues = [&] {
        // The generated file's indices are unsigned shorts, which GltfSpec::floats reads too.
        return spec.floats(spec.doc["meshes"][0]["primitives"][0]["indices"]);
    }();
    const std::vector<int> indices(indexValues.begin(), indexValues.end());
    const std::string scene = columnScene("tests/data/materials/world_position.material.yaml");
    for (double t : {0.0, 0.35, 1.3, 1.9}) {
        const std::vector<float> pixels = renderTargetFloat(scene, "hdr", kWidth, kHeight, {}, static_cast<float>(t));
        ASSERT_EQ(pixels.size(), std::size_t(kWidth * kHeight * 4));
        const Comparison now = compare(pixels, spec.skinned(column, 0, t), indices);
        std::printf("t = %.2f s: silhouette IoU %.4f over %d pixels, surface within %.2e m of the spec's pose", t, now.iou, now.covered, now.worstInside);
        EXPECT_GE(now.iou, 0.99) << "silhouette at t = " << t;
        EXPECT_GT(now.covered, 800) << "the column fills part of the view at t = " << t;
        EXPECT_LT(now.worstInside, 2e-4) << "surface positions within 1e-4 of the 2 m model at t = " << t;
        // Must differ: the pose 20 ms later is farther from what was drawn than the tolerance (not at rest, t = 0,
        // where the first key holds still).
        if (t > 0.0) {
            const Comparison later = compare(pixels, spec.skinned(column, 0, t + 0.02), indices);
            EXPECT_GT(later.worstInside, 2e-4) << "t = " << t << " against the pose at t + 20 ms";
            std::printf(" (%.2e m from the pose 20 ms later)", later.worstInside);
        }
        std::printf("\n");
    }
}

TEST_F(Skinning, CullingBoundsFollowThePose) {
    const test::GltfSpec spec("data/models/skinned_column.gltf");
    const int column = spec.nodeNamed("column");
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), columnScene(""), logger());
    ASSERT_TRUE(renderer) << renderer.diagnostics().str();
    render::Renderer& r = **renderer;
    ASSERT_EQ(r.scene().objects().size(), 1u);
    EXPECT_TRUE(r.scene().objects()[0].mesh->skinned);
    for (double t : {0.0, 0.5, 1.0, 1.6}) {
        r.render({64, 48, static_cast<float>(t)});
        const asset::Bounds b = r.scene().objects()[0].worldBounds;
        for (const glm::dvec3& p : spec.skinned(column, 0, t))
            for (int axis = 0; axis < 3; ++axis) {
                EXPECT_GE(p[axis], b.min[axis] - 1e-5) << "t = " << t;
                EXPECT_LE(p[axis], b.max[axis] + 1e-5) << "t = " << t;
            }
        // Not the bind-pose box, nor one that would contain any pose: at most the column's own extent and some.
        EXPECT_LT(b.max.y - b.min.y, 2.2f);
    }
}

}  // namespace
}  // namespace tessera::testing
