// Procedural meshes: unit normals, tangent frames that follow the UVs, outward winding, shared patch edges.
#include <cmath>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "tessera/geometry/procedural.hpp"

namespace tessera::geometry {
namespace {

using asset::MeshData;
using asset::Vertex;

constexpr float kEpsilon = 1e-4f;

// Per vertex: unit normal and tangent, tangent orthogonal to the normal, bitangent a unit vector along
// cross(normal, tangent) (a right-handed frame, which is what the shaders rebuild).
void expectFrames(const MeshData& mesh) {
    ASSERT_FALSE(mesh.vertices.empty());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vertex& v = mesh.vertices[i];
        SCOPED_TRACE(mesh.name + " vertex " + std::to_string(i));
        EXPECT_NEAR(glm::length(v.normal), 1.0f, kEpsilon);
        EXPECT_NEAR(glm::length(v.tangent), 1.0f, kEpsilon);
        EXPECT_NEAR(glm::dot(v.normal, v.tangent), 0.0f, kEpsilon);
        EXPECT_NEAR(glm::length(v.bitangent), 1.0f, kEpsilon);
        EXPECT_GT(glm::dot(v.bitangent, glm::cross(v.normal, v.tangent)), 1.0f - kEpsilon);
    }
}

struct Triangle {
    const Vertex* v[3];
    [[nodiscard]] glm::vec3 faceNormal() const { return glm::cross(v[1]->position - v[0]->position, v[2]->position - v[0]->position); }
};

template <typename F>
int forEachTriangle(const MeshData& mesh, F f) {
    EXPECT_EQ(mesh.indices.size() % 3, 0u);
    int degenerate = 0;
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        Triangle t{};
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t index = mesh.indices[i + static_cast<std::size_t>(k)];
            EXPECT_LT(index, mesh.vertices.size());
            if (index >= mesh.vertices.size()) return degenerate;
            t.v[k] = &mesh.vertices[index];
        }
        // Triangles collapsed onto a pole carry no surface.
        if (glm::length(t.faceNormal()) < 1e-7f) {
            ++degenerate;
            continue;
        }
        f(t, i / 3);
    }
    return degenerate;
}

// Closed meshes around the origin: every triangle counter-clockwise seen from outside, its face normal
// agreeing with its vertex normals, and the tangent frame following the UV gradients (tangent along
// dP/du, bitangent along dP/dv), so normal maps are neither mirrored nor rotated.
void expectOutwardTrianglesAndUvFrames(const MeshData& mesh) {
    forEachTriangle(mesh, [&](const Triangle& t, std::size_t index) {
        SCOPED_TRACE(mesh.name + " triangle " + std::to_string(index));
        const glm::vec3 n = t.faceNormal();
        EXPECT_GT(glm::dot(n, t.v[0]->position + t.v[1]->position + t.v[2]->position), 0.0f);
        for (const Vertex* v : t.v) EXPECT_GT(glm::dot(n, v->normal), 0.0f);
        const glm::vec3 e1 = t.v[1]->position - t.v[0]->position, e2 = t.v[2]->position - t.v[0]->position;
        const glm::vec2 d1 = t.v[1]->uv - t.v[0]->uv, d2 = t.v[2]->uv - t.v[0]->uv;
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) < 1e-9f) return;  // no UV area: no gradient to compare with
        const glm::vec3 dPdu = (e1 * d2.y - e2 * d1.y) / det;
        const glm::vec3 dPdv = (e2 * d1.x - e1 * d2.x) / det;
        for (const Vertex* v : t.v) {
            EXPECT_GT(glm::dot(v->tangent, dPdu), 0.0f);
            EXPECT_GT(glm::dot(v->bitangent, dPdv), 0.0f);
        }
    });
}

TEST(Procedural, SphereFramesAndWinding) {
    const MeshData sphere = makeSphere(2.0f, 24, 12);
    expectFrames(sphere);
    expectOutwardTrianglesAndUvFrames(sphere);
    for (const Vertex& v : sphere.vertices) {
        EXPECT_NEAR(glm::length(v.position), 2.0f, kEpsilon);
        EXPECT_NEAR(glm::length(v.normal * 2.0f - v.position), 0.0f, kEpsilon);
    }
}

TEST(Procedural, SphereTrianglesAreCounterClockwiseFromOutside) {
    const MeshData sphere = makeSphere(1.0f, 8, 4);
    int checked = 0;
    const int degenerate = forEachTriangle(sphere, [&](const Triangle& t, std::size_t) {
        EXPECT_GT(glm::dot(t.faceNormal(), t.v[0]->position), 0.0f);
        ++checked;
    });
    EXPECT_EQ(checked + degenerate, 8 * 4 * 2);
    EXPECT_GE(checked, 8 * 4 * 2 - 2 * 8);  // at most one collapsed triangle per quad touching a pole
}

TEST(Procedural, BoxFramesAndWinding) {
    const MeshData box = makeBox({1.0f, 2.0f, 3.0f});
    EXPECT_EQ(box.vertices.size(), 24u);
    EXPECT_EQ(box.indices.size(), 36u);
    expectFrames(box);
    expectOutwardTrianglesAndUvFrames(box);
    for (const Vertex& v : box.vertices) {
        // On the face its normal names: the position's component along the normal is the half size.
        const glm::vec3 half{0.5f, 1.0f, 1.5f};
        EXPECT_NEAR(glm::dot(v.position, v.normal), glm::dot(glm::abs(v.normal), half), kEpsilon);
    }
}

TEST(Procedural, CylinderFramesAndWinding) {
    const MeshData cylinder = makeCylinder(0.5f, 2.0f, 16);
    expectFrames(cylinder);
    expectOutwardTrianglesAndUvFrames(cylinder);
    for (const Vertex& v : cylinder.vertices) {
        EXPECT_LE(std::abs(v.position.y), 1.0f + kEpsilon);
        EXPECT_LE(glm::length(glm::vec2(v.position.x, v.position.z)), 0.5f + kEpsilon);
    }
}

TEST(Procedural, PatchGridHasFourIndicesPerPatch) {
    const MeshData grid = makePatchGrid({4.0f, 2.0f}, {4, 3});
    EXPECT_EQ(grid.topology, asset::Topology::Patches);
    EXPECT_EQ(grid.patchVertices, 4);
    EXPECT_EQ(grid.indices.size(), 4u * 4u * 3u);
    EXPECT_EQ(grid.vertices.size(), 5u * 4u);
    expectFrames(grid);
    const asset::Bounds b = grid.bounds();
    EXPECT_NEAR(b.min.x, -2.0f, kEpsilon);
    EXPECT_NEAR(b.max.x, 2.0f, kEpsilon);
    EXPECT_NEAR(b.min.z, -1.0f, kEpsilon);
    EXPECT_NEAR(b.max.z, 1.0f, kEpsilon);
}

TEST(Procedural, PatchCornersAreCounterClockwiseFromAboveAndFollowTheUvs) {
    const MeshData grid = makePatchGrid({4.0f, 2.0f}, {4, 3});
    for (std::size_t p = 0; p + 3 < grid.indices.size(); p += 4) {
        SCOPED_TRACE("patch " + std::to_string(p / 4));
        const Vertex& c0 = grid.vertices[grid.indices[p]];
        const Vertex& c1 = grid.vertices[grid.indices[p + 1]];
        const Vertex& c3 = grid.vertices[grid.indices[p + 3]];
        EXPECT_GT(glm::cross(c1.position - c0.position, c3.position - c0.position).y, 0.0f);
        // (0,0) (1,0) (1,1) (0,1) in patch UV: corner 1 is +U of corner 0, corner 3 is +V.
        EXPECT_GT(c1.uv.x, c0.uv.x);
        EXPECT_EQ(c1.uv.y, c0.uv.y);
        EXPECT_GT(c3.uv.y, c0.uv.y);
        EXPECT_GT(glm::dot(c1.position - c0.position, c0.tangent), 0.0f);
        EXPECT_GT(glm::dot(c3.position - c0.position, c0.bitangent), 0.0f);
    }
}

TEST(Procedural, NeighbouringPatchesShareTheirEdgeVertices) {
    const int nx = 4, nz = 3;
    const MeshData grid = makePatchGrid({4.0f, 2.0f}, {nx, nz});
    auto corner = [&](int x, int z, int k) { return grid.indices[static_cast<std::size_t>(((z * nx) + x) * 4 + k)]; };
    for (int z = 0; z < nz; ++z)
        for (int x = 0; x < nx; ++x) {
            SCOPED_TRACE("patch " + std::to_string(x) + "," + std::to_string(z));
            if (x + 1 < nx) {  // right edge (1, 2) is the next patch's left edge (0, 3)
                EXPECT_EQ(corner(x, z, 1), corner(x + 1, z, 0));
                EXPECT_EQ(corner(x, z, 2), corner(x + 1, z, 3));
            }
            if (z + 1 < nz) {  // far edge (3, 2) is the next row's near edge (0, 1)
                EXPECT_EQ(corner(x, z, 3), corner(x, z + 1, 0));
                EXPECT_EQ(corner(x, z, 2), corner(x, z + 1, 1));
            }
        }
    // Shared by index, hence bit-identical; and no two vertices at one place (no cracks from duplicates).
    for (std::size_t i = 0; i < grid.vertices.size(); ++i)
        for (std::size_t j = i + 1; j < grid.vertices.size(); ++j)
            EXPECT_GT(glm::length(grid.vertices[i].position - grid.vertices[j].position), 1e-3f) << i << " " << j;
}

TEST(Procedural, MeshSpecAppliesUvScale) {
    describe::MeshSpec spec;
    spec.kind = describe::MeshKind::Box;
    spec.boxSize = glm::vec3(1.0f);
    spec.uvScale = {2.0f, 3.0f};
    const MeshData scaled = makeMesh(spec);
    const MeshData plain = makeBox(glm::vec3(1.0f));
    ASSERT_EQ(scaled.vertices.size(), plain.vertices.size());
    for (std::size_t i = 0; i < plain.vertices.size(); ++i) EXPECT_EQ(scaled.vertices[i].uv, plain.vertices[i].uv * glm::vec2(2.0f, 3.0f));
    EXPECT_TRUE(makeMesh(describe::MeshSpec{.kind = describe::MeshKind::Model}).vertices.empty());
}

}  // namespace
}  // namespace tessera::geometry
