#pragma once
// What a model file brings to deform its meshes, from Assimp's post-processed meshes: skins (joints, weights, inverse
// bind matrices) and morph targets (model_deform.cpp).
#include <string>
#include <vector>

#include <assimp/mesh.h>
#include <assimp/scene.h>

#include "gltf_document.hpp"

#include "tessera/asset/model_data.hpp"
#include "tessera/core/diagnostic.hpp"

namespace tessera::asset::detail {

// A skinned mesh's influences per vertex (its eight largest, normalised to sum to one) and its bones' inverse bind
// matrices; the bones' names go into `boneNames` for resolveSkinJoints.
void convertSkin(const aiMesh& mesh, const std::string& label, const std::string& path, MeshData& data, ModelSkin& skin,
                 std::vector<std::string>& boneNames, Diagnostics& out);
// The TEXCOORD_0, TEXCOORD_1 and COLOR_0 displacements of a glTF document's morph targets, written into Assimp's
// raw scene (before post-processing) as the targets' texture coordinates and colours: Assimp 5.2 reads only POSITION,
// NORMAL and TANGENT targets, but gives each target a copy of the base mesh's other attributes and carries them
// through its post-processing (vertex joining included) like positions. In the raw scene a glTF primitive is one
// mesh, in file order, its vertices in accessor order. Targets of other sets are warned about.
void addGltfTargetAttributes(const std::string& path, const GltfJson& doc, const GltfBuffers& buffers, aiScene& raw, Diagnostics& out);
// Morph targets as displacements from the base mesh.
void convertMorphTargets(const aiMesh& mesh, const std::string& label, const std::string& path, MeshData& data, Diagnostics& out);
// The node of each joint of each mesh's skin, by the bone's name (the node tree must be read).
void resolveSkinJoints(const std::vector<std::vector<std::string>>& boneNames, const std::string& path, ModelData& model, Diagnostics& out);

}  // namespace tessera::asset::detail
