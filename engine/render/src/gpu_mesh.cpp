#include "tessera/render/gpu_mesh.hpp"

#include "tessera/asset/mesh_lod.hpp"

#include <atomic>

#include <cstddef>
#include <span>

namespace tessera::render {

GpuMesh GpuMesh::upload(const asset::MeshData& mesh, const std::string& label) {
    static std::atomic<std::uint32_t> next{0};
    GpuMesh out;
    out.serial = next++;
    out.vertexArray = gl::VertexArray(label);
    out.vertices = gl::Buffer(label + " vertices", std::span<const asset::Vertex>(mesh.vertices));
    out.indexCount = static_cast<GLsizei>(mesh.indices.size());
    out.lods.push_back({0, out.indexCount, 0.0f});
    std::vector<std::uint32_t> indices = mesh.indices;
    // A deformed mesh keeps its full detail: a level's error bound holds for the rest shape, not for a pose (a bent
    // column's simplified tip cast a shadow 7 px short).
    const bool deformed = !mesh.skin.empty() || !mesh.morphTargets.empty();
    for (asset::MeshLod& lod : deformed ? std::vector<asset::MeshLod>{} : asset::buildLods(mesh)) {
        out.lods.push_back({static_cast<GLuint>(indices.size()), static_cast<GLsizei>(lod.indices.size()), lod.error});
        indices.insert(indices.end(), lod.indices.begin(), lod.indices.end());
    }
    out.indices = gl::Buffer(label + " indices", std::span<const std::uint32_t>(indices));
    out.patches = mesh.topology == asset::Topology::Patches;
    out.primitive = mesh.topology == asset::Topology::Points ? GL_POINTS : mesh.topology == asset::Topology::Lines ? GL_LINES : GL_TRIANGLES;
    out.patchVertices = mesh.patchVertices;
    out.bounds = mesh.bounds();
    out.vertexCount = static_cast<GLsizei>(mesh.vertices.size());
    out.morphTargets = static_cast<int>(mesh.morphTargets.size());
    out.vertexArray.vertexBuffer(out.vertices, sizeof(asset::Vertex));
    out.vertexArray.indexBuffer(out.indices);
    out.vertexArray.attribute(0, 3, offsetof(asset::Vertex, position));
    out.vertexArray.attribute(1, 3, offsetof(asset::Vertex, normal));
    out.vertexArray.attribute(2, 2, offsetof(asset::Vertex, uv));
    out.vertexArray.attribute(3, 3, offsetof(asset::Vertex, tangent));
    out.vertexArray.attribute(4, 3, offsetof(asset::Vertex, bitangent));
    out.vertexArray.attribute(5, 2, offsetof(asset::Vertex, uv1));
    out.vertexArray.attribute(6, 4, offsetof(asset::Vertex, color));
    if (!mesh.skin.empty() && mesh.skin.size() == mesh.vertices.size()) {
        out.skinned = true;
        out.skin = gl::Buffer(label + " skin", std::span<const asset::SkinInfluences>(mesh.skin));
        out.vertexArray.secondVertexBuffer(out.skin, sizeof(asset::SkinInfluences));
        out.vertexArray.secondAttribute(8, 4, GL_UNSIGNED_SHORT, offsetof(asset::SkinInfluences, joints));
        out.vertexArray.secondAttribute(9, 4, GL_UNSIGNED_SHORT, offsetof(asset::SkinInfluences, joints) + sizeof(glm::u16vec4));
        out.vertexArray.secondAttribute(10, 4, GL_FLOAT, offsetof(asset::SkinInfluences, weights));
        out.vertexArray.secondAttribute(11, 4, GL_FLOAT, offsetof(asset::SkinInfluences, weights) + sizeof(glm::vec4));
    }
    return out;
}

}  // namespace tessera::render
