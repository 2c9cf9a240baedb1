#pragma once
// A mesh uploaded to the GPU: interleaved asset::Vertex data (locations 0 position, 1 normal, 2 uv,
// 3 tangent, 4 bitangent) and 32-bit indices.
#include <cstdint>

#include "tessera/asset/mesh_data.hpp"
#include "tessera/gl/objects.hpp"

namespace tessera::render {

struct GpuMesh {
    gl::VertexArray vertexArray;
    gl::Buffer vertices;
    gl::Buffer indices;
    GLsizei indexCount = 0;
    bool patches = false;
    int patchVertices = 0;
    asset::Bounds bounds;
    mutable GLuint instanceSource = 0;  // the buffer its per-instance object indices come from (render world)
    std::uint32_t serial = 0;           // unique in the process, in order of upload: the render world's sort ranks by it

    static GpuMesh upload(const asset::MeshData& mesh, const std::string& label);
};

}  // namespace tessera::render
