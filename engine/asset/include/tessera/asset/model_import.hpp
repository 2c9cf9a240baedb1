#pragma once
// Model import through Assimp into plain MeshData. Hostile input gives diagnostics, never a crash or hang.
#include <string>
#include <vector>

#include "tessera/asset/mesh_data.hpp"
#include "tessera/core/result.hpp"

namespace tessera::asset {

// Texture paths a model file names for one of its materials (absolute or relative to the model file's folder,
// already resolved to a path that can be opened; empty when the file names none).
struct ModelMaterialTextures {
    std::string name;
    std::string color;
    std::string normal;
    std::string ambientOcclusion;
    std::string roughness;
};

struct ModelData {
    std::vector<MeshData> meshes;                 // triangles, with normals, UVs, tangents and bitangents
    std::vector<int> meshMaterial;                // index into materials, per mesh
    std::vector<ModelMaterialTextures> materials;
};

struct ModelImportLimits {
    std::size_t maxVertices = 4'000'000;
    std::size_t maxFileBytes = 256u * 1024u * 1024u;
};

// glTF 2 (.gltf/.glb), OBJ, FBX and whatever else Assimp reads. Errors name the file.
[[nodiscard]] Result<ModelData> importModel(const std::string& path, const ModelImportLimits& limits = {});

}  // namespace tessera::asset
