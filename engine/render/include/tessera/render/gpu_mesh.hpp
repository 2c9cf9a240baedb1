#pragma once
// A mesh uploaded to the GPU: interleaved asset::Vertex data (locations 0 position, 1 normal, 2 uv,
// 3 tangent, 4 bitangent, 5 uv1, 6 colour; a skinned mesh's joints 8-9 and weights 10-11 from a second stream) and 32-bit indices; a triangle mesh's coarser levels of detail (asset::buildLods) follow its
// own indices in the same buffer.
#include <cstdint>
#include <vector>

#include "tessera/asset/mesh_data.hpp"
#include "tessera/gl/objects.hpp"

namespace tessera::render {

struct GpuMesh {
    gl::VertexArray vertexArray;
    gl::Buffer vertices;
    gl::Buffer indices;
    gl::Buffer skin;            // a skinned mesh's asset::SkinInfluences per vertex (locations 8-11), else empty
    GLsizei indexCount = 0;
    struct Lod {
        GLuint firstIndex = 0;
        GLsizei indexCount = 0;
        float error = 0.0f;  // how far it may lie from the full mesh, in the mesh's units
    };
    std::vector<Lod> lods;  // [0] the mesh itself, then coarser ones (none for patches and small meshes)
    bool patches = false;
    GLenum primitive = GL_TRIANGLES;  // GL_POINTS, GL_LINES (glTF modes 0-3) or GL_TRIANGLES; patches draw GL_PATCHES
    bool skinned = false;
    int morphTargets = 0;       // a morphed mesh's target count (their displacements live in the scene's buffer)
    GLsizei vertexCount = 0;
    int patchVertices = 0;
    asset::Bounds bounds;
    mutable GLuint instanceSource = 0;  // the buffer its per-instance object indices come from (render world)
    std::uint32_t serial = 0;           // unique in the process, in order of upload: the render world's sort ranks by it

    static GpuMesh upload(const asset::MeshData& mesh, const std::string& label);
};

}  // namespace tessera::render
