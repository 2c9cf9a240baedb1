#include "tessera/asset/mesh_lod.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include <meshoptimizer.h>

namespace tessera::asset {

namespace {

// Distance from p to triangle abc (Ericson, Real-Time Collision Detection 5.1.5: the closest point by regions).
float pointTriangleDistance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0f && d2 <= 0.0f) return glm::length(p - a);
    const glm::vec3 bp = p - b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0f && d4 <= d3) return glm::length(p - b);
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) return glm::length(p - (a + ab * (d1 / (d1 - d3))));
    const glm::vec3 cp = p - c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0f && d5 <= d6) return glm::length(p - c);
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) return glm::length(p - (a + ac * (d2 / (d2 - d6))));
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0.0f && d4 - d3 >= 0.0f && d5 - d6 >= 0.0f) return glm::length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
    const float denom = 1.0f / (va + vb + vc);
    return glm::length(p - (a + ab * (vb * denom) + ac * (vc * denom)));
}

// How far the full mesh's vertices lie from the level's surface (the farthest one): meshoptimizer's own error is
// a quadric estimate that measured up to 2.4x short of this on a sphere. Triangles are skipped by their bounding
// spheres once a vertex has a nearer one.
float measuredError(const MeshData& mesh, const std::vector<std::uint32_t>& level) {
    struct Sphere {
        glm::vec3 centre;
        float radius;
    };
    std::vector<Sphere> spheres(level.size() / 3);
    for (std::size_t t = 0; t < spheres.size(); ++t) {
        const glm::vec3 &a = mesh.vertices[level[3 * t]].position, &b = mesh.vertices[level[3 * t + 1]].position, &c = mesh.vertices[level[3 * t + 2]].position;
        const glm::vec3 centre = (a + b + c) / 3.0f;
        spheres[t] = {centre, std::sqrt(std::max({glm::dot(a - centre, a - centre), glm::dot(b - centre, b - centre), glm::dot(c - centre, c - centre)}))};
    }
    float worst = 0.0f;
    for (const Vertex& v : mesh.vertices) {
        float nearest = std::numeric_limits<float>::max();
        for (std::size_t t = 0; t < spheres.size() && nearest > worst; ++t) {
            if (glm::length(v.position - spheres[t].centre) - spheres[t].radius >= nearest) continue;
            nearest = std::min(nearest, pointTriangleDistance(v.position, mesh.vertices[level[3 * t]].position, mesh.vertices[level[3 * t + 1]].position,
                                                              mesh.vertices[level[3 * t + 2]].position));
        }
        // `nearest > worst` ended the loop early only when this vertex cannot raise the maximum.
        if (nearest != std::numeric_limits<float>::max()) worst = std::max(worst, nearest);
    }
    return worst;
}

}  // namespace

std::vector<MeshLod> buildLods(const MeshData& mesh, int maxLevels, std::size_t minTriangles) {
    std::vector<MeshLod> out;
    if (mesh.topology != Topology::Triangles || mesh.vertices.empty() || mesh.indices.size() < 6 * minTriangles ||
        mesh.indices.size() > 3 * kMaxLodTriangles)
        return out;
    const float* positions = &mesh.vertices[0].position.x;
    const std::size_t stride = sizeof(Vertex), vertexCount = mesh.vertices.size();
    const float scale = meshopt_simplifyScale(positions, vertexCount, stride);
    std::vector<std::uint32_t> source = mesh.indices, scratch(mesh.indices.size());
    float estimate = 0.0f;
    for (int level = 1; level <= maxLevels; ++level) {
        const std::size_t target = source.size() / 2 / 3 * 3;
        if (target < 3 * minTriangles) break;
        float relative = 0.0f;
        // Each level from the one before (about twice the work of one pass over the mesh in all); its error against
        // the full mesh is at most the sum of the steps' (any error allowed in a step: the count decides).
        const std::size_t count = meshopt_simplify(scratch.data(), source.data(), source.size(), positions, vertexCount, stride, target, 1.0f, 0,
                                                   &relative);
        if (count < 3 * minTriangles || count * 5 > source.size() * 4) break;
        MeshLod lod;
        lod.indices.assign(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(count));
        // The larger of the simplifier's estimate (summed over the steps) and the distance measured at the full
        // mesh's vertices; never finer than the level before.
        estimate += relative * scale;
        lod.error = std::max({estimate, measuredError(mesh, lod.indices), out.empty() ? 0.0f : out.back().error});
        // A level that moves the surface by a quarter of the mesh's size has lost its shape: the chain ends.
        if (lod.error > 0.25f * scale) break;
        source = lod.indices;
        out.push_back(std::move(lod));
    }
    return out;
}

}  // namespace tessera::asset
