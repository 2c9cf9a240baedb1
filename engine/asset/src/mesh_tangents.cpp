#include "tessera/asset/mesh_tangents.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <unordered_map>

namespace tessera::asset {

namespace {

glm::vec3 perpendicular(const glm::vec3& n) {
    const glm::vec3 axis = std::fabs(n.y) < 0.9f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
    return glm::normalize(glm::cross(axis, n));
}

glm::vec3 unitNormal(const Vertex& v) {
    const float length = glm::length(v.normal);
    return std::isfinite(length) && length > 1e-20f ? v.normal / length : glm::vec3(0.0f, 1.0f, 0.0f);
}

// Vertices equal in position, normal and uv (bit for bit, as the reference compares them) share one id.
std::vector<std::uint32_t> weldedIds(const std::vector<Vertex>& vertices) {
    struct Key {
        float values[8];
        bool operator<(const Key& other) const { return std::memcmp(values, other.values, sizeof values) < 0; }
    };
    std::map<Key, std::uint32_t> seen;
    std::vector<std::uint32_t> ids(vertices.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        const Vertex& v = vertices[i];
        Key key{{v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y, v.normal.z, v.uv.x, v.uv.y}};
        for (float& f : key.values)
            if (f == 0.0f) f = 0.0f;  // -0 and +0 are one value
        ids[i] = seen.emplace(key, static_cast<std::uint32_t>(i)).first->second;
    }
    return ids;
}

}  // namespace

std::size_t generateTangents(MeshData& mesh) {
    std::vector<Vertex>& vertices = mesh.vertices;
    const std::size_t triangles = mesh.indices.size() / 3;
    for (std::uint32_t index : mesh.indices)
        if (index >= vertices.size()) return 0;  // the importer refuses such a mesh before this
    const std::vector<std::uint32_t> welded = weldedIds(vertices);

    // Per triangle: the unit direction of +U in its plane and the uv orientation (+1, -1; 0: no uv area).
    std::vector<glm::vec3> faceTangent(triangles, glm::vec3(0.0f));
    std::vector<int> orientation(triangles, 0);
    for (std::size_t t = 0; t < triangles; ++t) {
        const Vertex& a = vertices[mesh.indices[3 * t]];
        const Vertex& b = vertices[mesh.indices[3 * t + 1]];
        const Vertex& c = vertices[mesh.indices[3 * t + 2]];
        const glm::vec3 d1 = b.position - a.position, d2 = c.position - a.position;
        const glm::vec2 s1 = b.uv - a.uv, s2 = c.uv - a.uv;
        const float area = s1.x * s2.y - s1.y * s2.x;
        const glm::vec3 os = s2.y * d1 - s1.y * d2;  // dP/du scaled by the signed uv area
        const float length = glm::length(os);
        if (!(std::fabs(area) > 0.0f) || !(length > 0.0f) || !std::isfinite(length)) continue;
        orientation[t] = area > 0.0f ? 1 : -1;
        faceTangent[t] = os / length * static_cast<float>(orientation[t]);  // +U whichever way the uvs wind
    }

    // Sums per (welded vertex, orientation): the face tangent in the corner's tangent plane, times the corner angle.
    auto groupOf = [](std::uint32_t id, int sign) { return (static_cast<std::uint64_t>(id) << 1) | (sign < 0 ? 1u : 0u); };
    std::unordered_map<std::uint64_t, glm::vec3> sums;
    for (std::size_t t = 0; t < triangles; ++t) {
        if (orientation[t] == 0) continue;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = mesh.indices[3 * t + k];
            const glm::vec3 n = unitNormal(vertices[i]);
            const glm::vec3 p = vertices[i].position;
            glm::vec3 e1 = vertices[mesh.indices[3 * t + (k + 1) % 3]].position - p;
            glm::vec3 e2 = vertices[mesh.indices[3 * t + (k + 2) % 3]].position - p;
            e1 -= n * glm::dot(n, e1);
            e2 -= n * glm::dot(n, e2);
            const float l1 = glm::length(e1), l2 = glm::length(e2);
            const float angle = l1 > 0.0f && l2 > 0.0f ? std::acos(std::clamp(glm::dot(e1, e2) / (l1 * l2), -1.0f, 1.0f)) : 0.0f;
            glm::vec3 tangent = faceTangent[t] - n * glm::dot(n, faceTangent[t]);
            const float length = glm::length(tangent);
            if (!(length > 0.0f)) continue;
            sums[groupOf(welded[i], orientation[t])] += tangent / length * angle;
        }
    }

    // Each corner's group (a triangle without uv area joins the vertex's positive group if it has one), then each
    // vertex its corners' group: the first it meets, a copy for another.
    std::vector<std::uint64_t> vertexGroup(vertices.size(), ~std::uint64_t(0));
    std::map<std::pair<std::uint32_t, std::uint64_t>, std::uint32_t> copies;
    const std::size_t original = vertices.size();
    for (std::size_t t = 0; t < triangles; ++t)
        for (int k = 0; k < 3; ++k) {
            std::uint32_t& index = mesh.indices[3 * t + k];
            const std::uint32_t id = welded[index];
            int sign = orientation[t];
            if (sign == 0) sign = sums.count(groupOf(id, 1)) || !sums.count(groupOf(id, -1)) ? 1 : -1;
            const std::uint64_t group = groupOf(id, sign);
            if (vertexGroup[index] == ~std::uint64_t(0) || vertexGroup[index] == group) {
                vertexGroup[index] = group;
                continue;
            }
            const auto [found, added] = copies.emplace(std::make_pair(index, group), static_cast<std::uint32_t>(vertices.size()));
            if (added) {
                const std::uint32_t from = index;
                vertices.push_back(vertices[from]);
                vertexGroup.push_back(group);
                if (!mesh.skin.empty()) mesh.skin.push_back(mesh.skin[from]);
                for (MorphTarget& target : mesh.morphTargets) {
                    for (auto* list : {&target.position, &target.normal, &target.tangent})
                        if (!list->empty()) list->push_back((*list)[from]);
                    for (auto* list : {&target.uv0, &target.uv1})
                        if (!list->empty()) list->push_back((*list)[from]);
                    if (!target.color.empty()) target.color.push_back(target.color[from]);
                    if (std::binary_search(target.moved.begin(), target.moved.end(), from)) target.moved.push_back(found->second);
                }
            }
            index = found->second;
        }

    for (std::size_t i = 0; i < vertices.size(); ++i) {
        Vertex& v = vertices[i];
        const glm::vec3 n = unitNormal(v);
        const std::uint64_t group = vertexGroup[i];
        glm::vec3 tangent(0.0f);
        if (group != ~std::uint64_t(0))
            if (auto sum = sums.find(group); sum != sums.end()) tangent = sum->second - n * glm::dot(n, sum->second);
        const float length = glm::length(tangent);
        tangent = length > 1e-12f && std::isfinite(length) ? tangent / length : perpendicular(n);
        const float sign = group != ~std::uint64_t(0) && (group & 1u) ? -1.0f : 1.0f;
        v.tangent = tangent;
        v.bitangent = glm::cross(n, tangent) * sign;
    }
    return vertices.size() - original;
}

}  // namespace tessera::asset
