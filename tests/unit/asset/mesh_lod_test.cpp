// Levels of detail (asset::buildLods): fewer triangles level by level, and an error that bounds how far the
// surface moved - checked by brute force here, in double precision, at the full mesh's vertices and at the centres
// of its triangles (meshoptimizer's own estimate failed this by up to 2.4x, which is why the error is measured).
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "tessera/asset/mesh_lod.hpp"

namespace tessera::asset {
namespace {

// A UV sphere with a seam (the first column repeated with u = 1) and one vertex per ring at the poles' rows,
// as the engine's procedural sphere makes it.
MeshData uvSphere(float radius, int segments, int rings) {
    MeshData m;
    for (int r = 0; r <= rings; ++r)
        for (int s = 0; s <= segments; ++s) {
            const float v = float(r) / float(rings), u = float(s) / float(segments);
            const float theta = v * 3.14159265f, phi = u * 6.28318531f;
            Vertex x;
            x.normal = glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
            x.position = x.normal * radius;
            x.uv = glm::vec2(u, v);
            m.vertices.push_back(x);
        }
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const std::uint32_t a = std::uint32_t(r * (segments + 1) + s), b = a + 1, c = a + std::uint32_t(segments + 1), d = c + 1;
            if (r > 0) m.indices.insert(m.indices.end(), {a, c, b});
            if (r + 1 < rings) m.indices.insert(m.indices.end(), {b, c, d});
        }
    return m;
}

double pointTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    // Ericson, Real-Time Collision Detection 5.1.5: the closest point by Voronoi regions.
    const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return glm::length(p - a);
    const glm::dvec3 bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return glm::length(p - b);
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return glm::length(p - (a + ab * (d1 / (d1 - d3))));
    const glm::dvec3 cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return glm::length(p - c);
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return glm::length(p - (a + ac * (d2 / (d2 - d6))));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return glm::length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
    const double denom = 1.0 / (va + vb + vc);
    return glm::length(p - (a + ab * (vb * denom) + ac * (vc * denom)));
}

TEST(MeshLod, EachLevelHasFewerTrianglesAndAnErrorThatBoundsTheSurfaceMoved) {
    const MeshData sphere = uvSphere(1.5f, 48, 24);
    const std::vector<MeshLod> lods = buildLods(sphere);
    ASSERT_GE(lods.size(), 3u);
    std::size_t previous = sphere.indices.size();
    float previousError = 0.0f;
    for (std::size_t k = 0; k < lods.size(); ++k) {
        SCOPED_TRACE("level " + std::to_string(k + 1));
        const MeshLod& lod = lods[k];
        ASSERT_EQ(lod.indices.size() % 3, 0u);
        EXPECT_LE(lod.indices.size() * 5, previous * 4);
        EXPECT_GE(lod.indices.size(), 3u * 32);
        EXPECT_GE(lod.error, previousError);
        EXPECT_GT(lod.error, 0.0f);
        for (std::uint32_t i : lod.indices) ASSERT_LT(i, sphere.vertices.size());
        // The full mesh against the level's surface: its vertices no further than the error (which is measured at
        // them), and the centres of its triangles - points the measurement never saw - within a quarter more; and
        // the level does move the surface (it is not the mesh).
        const auto distance = [&](const glm::dvec3& p) {
            double nearest = 1e30;
            for (std::size_t t = 0; t < lod.indices.size(); t += 3)
                nearest = std::min(nearest, pointTriangle(p, glm::dvec3(sphere.vertices[lod.indices[t]].position),
                                                          glm::dvec3(sphere.vertices[lod.indices[t + 1]].position),
                                                          glm::dvec3(sphere.vertices[lod.indices[t + 2]].position)));
            return nearest;
        };
        double worst = 0.0, worstCentre = 0.0;
        for (const Vertex& v : sphere.vertices) worst = std::max(worst, distance(glm::dvec3(v.position)));
        for (std::size_t t = 0; t < sphere.indices.size(); t += 3)
            worstCentre = std::max(worstCentre, distance((glm::dvec3(sphere.vertices[sphere.indices[t]].position) +
                                                          glm::dvec3(sphere.vertices[sphere.indices[t + 1]].position) +
                                                          glm::dvec3(sphere.vertices[sphere.indices[t + 2]].position)) / 3.0));
        EXPECT_LE(worst, lod.error * 1.001 + 1e-6) << lod.indices.size() / 3 << " triangles";
        EXPECT_LE(worstCentre, lod.error * 1.25 + 1e-6) << lod.indices.size() / 3 << " triangles";
        EXPECT_GT(worst, 0.0);
        EXPECT_LT(lod.error, 0.25 * 3.0) << "a level that lost the sphere's shape";
        std::printf("level %zu: %zu triangles, error %.4f, farthest full-mesh vertex %.4f, triangle centre %.4f\n", k + 1, lod.indices.size() / 3,
                    double(lod.error), worst, worstCentre);
        previous = lod.indices.size();
        previousError = lod.error;
    }
}

TEST(MeshLod, NoLevelsForPatchesSmallMeshesOrHugeOnes) {
    MeshData patches = uvSphere(1.0f, 48, 24);
    patches.topology = Topology::Patches;
    EXPECT_TRUE(buildLods(patches).empty());
    EXPECT_TRUE(buildLods(uvSphere(1.0f, 6, 4)).empty());  // 36 triangles
    MeshData huge = uvSphere(1.0f, 400, 100);               // about 80 000 triangles
    ASSERT_GT(huge.indices.size() / 3, kMaxLodTriangles);
    EXPECT_TRUE(buildLods(huge).empty());
}

}  // namespace
}  // namespace tessera::asset
