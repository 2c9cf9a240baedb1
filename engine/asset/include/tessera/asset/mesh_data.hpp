#pragma once
// CPU-side meshes (no GL): what procedural generators and the model importer produce.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace tessera::asset {

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 1.0f, 0.0f};
    glm::vec2 uv{0.0f};
    glm::vec3 tangent{1.0f, 0.0f, 0.0f};    // along +U
    glm::vec3 bitangent{0.0f, 0.0f, 1.0f};  // along +V
    glm::vec2 uv1{0.0f};                    // second texture coordinate set (glTF TEXCOORD_1); the first where a mesh has one set
    glm::vec4 color{1.0f};                  // vertex colour, linear RGBA (glTF COLOR_0); white where a mesh has none
};

enum class Topology { Triangles, Patches };  // Patches: `patchVertices` control points per patch

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
};

struct MeshData {
    std::string name;
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
    Topology topology = Topology::Triangles;
    int patchVertices = 0;

    [[nodiscard]] Bounds bounds() const;
};

}  // namespace tessera::asset
