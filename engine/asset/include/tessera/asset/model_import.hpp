#pragma once
// Model import through Assimp into plain MeshData. Hostile input gives diagnostics, never a crash or hang.
#include <string>
#include <vector>

#include "tessera/asset/asset_roots.hpp"
#include "tessera/asset/model_data.hpp"
#include "tessera/core/result.hpp"

namespace tessera::asset {

struct ModelImportLimits {
    std::size_t maxVertices = 4'000'000;
    std::size_t maxFileBytes = 256u * 1024u * 1024u;
    // Files the model names (buffers, images, .mtl) are read only from its own folder (and below) or from inside
    // these roots; others are refused with a message (errors for geometry, warnings for textures).
    const AssetRoots* roots = nullptr;
    // glTF: the scene to import, by name or index (a scene's `model: {scene: ...}`); empty: the file's default scene.
    std::string scene;
};

// glTF 2 (.gltf/.glb), OBJ, FBX and whatever else Assimp reads. Errors name the file (and for glTF the
// document path, e.g. meshes[0].primitives[1]). Meshes stay in their nodes' space; glTF materials, cameras and
// lights are read from the document itself (Assimp 5.2 drops ranges, samplers and rotates texture transforms),
// index for index with Assimp's meshes and nodes. Skins and morph targets are not applied: a warning says so.
[[nodiscard]] Result<ModelData> importModel(const std::string& path, const ModelImportLimits& limits = {});

}  // namespace tessera::asset
