#pragma once
// What the importer reads from a glTF document itself rather than from Assimp's scene: materials with their
// textures, samplers and extensions, cameras, KHR_lights_punctual, embedded images, the buffer files, and the
// features it does not implement (skins, morph targets, unsupported extensions), reported with positions.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf_preflight.hpp"
#include "model_validate.hpp"
#include "tessera/asset/model_data.hpp"
#include "tessera/core/diagnostic.hpp"

struct aiNode;

namespace tessera::asset::detail {

// Fills model.pbrMaterials (one per glTF material, in order), cameras, lights, images and files. Texture files
// are resolved against the model's folder; one `scope` refuses is left out with a warning.
void readGltfDocument(const std::string& path, const std::string& contents, const GltfJson& doc, const ModelFileScope& scope,
                      ModelData& model, Diagnostics& out);

// glTF material `index` (`m`, its JSON) with its extensions, each texture read by `texture` (a textureInfo and the
// material's name for messages); values clamped into glTF's ranges (gltf_materials.cpp).
using GltfTextureReader = std::function<ModelTexture(const nlohmann::json& info, const std::string& where)>;
[[nodiscard]] ModelMaterial readGltfMaterial(const GltfTextureReader& texture, const nlohmann::json& m, std::size_t index);

// The bytes of glTF buffer `index` (the .glb chunk, a data URI, a file `scope` allows; read once), empty when it has none.
using GltfBuffers = std::function<std::shared_ptr<const std::string>(int index)>;
[[nodiscard]] GltfBuffers gltfBuffers(const std::string& path, const std::string& contents, const GltfJson& doc, const ModelFileScope& scope);

// What the preflight cannot see without reading the buffers: every primitive's index values against its vertex
// count (Assimp drops a triangle with a bad index without a word, so a file with one drew 11 of 12 triangles) and
// every sampler's key times finite and increasing. Errors name meshes[m].primitives[p] / animations[a].samplers[s].
void checkAccessorValues(const std::string& path, const std::string& contents, const GltfJson& doc, const ModelFileScope& scope, Diagnostics& out);

// For each ModelData node (built from Assimp's tree, parents first), the glTF node it came from, or -1 (the
// root Assimp adds above several scene roots). Matched by position in the tree (Assimp keeps glTF's child
// order), checked by name.
[[nodiscard]] std::vector<int> matchGltfNodes(const GltfJson& doc, const aiNode& root, std::size_t nodeCount);

// Attaches cameras and lights to the nodes that carry them (`gltfNode` from matchGltfNodes).
void attachGltfNodes(const GltfJson& doc, const std::vector<int>& gltfNode, ModelData& model);

// EXT_mesh_gpu_instancing: each instance of a node becomes a child node of it with the instance's transform and
// the node's meshes (the node then draws none itself); drawn like any nodes, the render world instances them. At most
// kMaxInstances per file.
inline constexpr std::size_t kMaxInstances = 131072;
void readGltfInstances(const std::string& path, const GltfJson& doc, const std::vector<int>& gltfNode, const GltfBuffers& buffers, ModelData& model,
                       Diagnostics& out);

// KHR_materials_variants: model.variants and model.meshVariants, each model mesh being one primitive in document
// order (a warning where the counts differ and the mappings cannot be matched).
void readGltfVariants(const std::string& path, const GltfJson& doc, ModelData& model, Diagnostics& out);

// Where `needle` ("\"skins\"") first occurs in the document, as a position in `path` (glb: the JSON chunk's line).
[[nodiscard]] SourcePos gltfPosition(const std::string& path, const GltfJson& doc, const std::string& needle);

}  // namespace tessera::asset::detail
