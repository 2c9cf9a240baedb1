#pragma once
// CPU-side meshes (no GL): what procedural generators and the model importer produce.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/type_precision.hpp>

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

// Up to eight joints influencing one vertex of a skinned mesh (glTF JOINTS_0/WEIGHTS_0 and JOINTS_1/WEIGHTS_1):
// indices into the mesh's skin (asset::ModelSkin::joints), weights that sum to one (unused slots weigh 0).
struct SkinInfluences {
    glm::u16vec4 joints[2]{glm::u16vec4(0), glm::u16vec4(0)};
    glm::vec4 weights[2]{glm::vec4(0.0f), glm::vec4(0.0f)};
};

// One morph target of a mesh (glTF mesh.primitives[].targets): per-vertex displacements, each list empty where the
// target does not move that attribute.
struct MorphTarget {
    std::vector<glm::vec3> position;
    std::vector<glm::vec3> normal;
    std::vector<glm::vec3> tangent;
    std::vector<glm::vec2> uv0, uv1;  // texture coordinate sets 0 and 1 (glTF TEXCOORD_0/1, v up as Vertex::uv)
    std::vector<glm::vec4> color;     // vertex colour (glTF COLOR_0)
    glm::vec3 lowest{0.0f}, highest{0.0f};  // the smallest and largest position displacement per axis (bounds of a pose)
    std::vector<std::uint32_t> moved;       // the vertices whose position it displaces
};

// Patches: `patchVertices` control points per patch. Points and Lines (glTF modes 0-3; loops and strips arrive as line
// lists): one or two indices per primitive, drawn without shadows, their material unlit when the file gives no normals.
enum class Topology { Triangles, Patches, Points, Lines };

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
};

struct MeshData {
    std::string name;
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
    std::vector<SkinInfluences> skin;  // one per vertex for a skinned mesh; empty for a rigid one
    std::vector<MorphTarget> morphTargets;  // weighted by its node's ModelNode::weights, before skinning
    Topology topology = Topology::Triangles;
    int patchVertices = 0;
    bool hasNormals = true;  // false: points or lines the file gave no normals (glTF: drawn unlit)

    [[nodiscard]] Bounds bounds() const;
};

}  // namespace tessera::asset
