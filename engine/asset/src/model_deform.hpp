#pragma once
// What a model file brings to deform its meshes, from Assimp's post-processed meshes: skins (joints, weights, inverse
// bind matrices) and morph targets (model_deform.cpp).
#include <string>
#include <vector>

#include <assimp/mesh.h>

#include "tessera/asset/model_data.hpp"
#include "tessera/core/diagnostic.hpp"

namespace tessera::asset::detail {

// A skinned mesh's influences per vertex (its eight largest, normalised to sum to one) and its bones' inverse bind
// matrices; the bones' names go into `boneNames` for resolveSkinJoints.
void convertSkin(const aiMesh& mesh, const std::string& label, const std::string& path, MeshData& data, ModelSkin& skin,
                 std::vector<std::string>& boneNames, Diagnostics& out);
// Morph targets as displacements from the base mesh.
void convertMorphTargets(const aiMesh& mesh, const std::string& label, const std::string& path, MeshData& data, Diagnostics& out);
// The node of each joint of each mesh's skin, by the bone's name (the node tree must be read).
void resolveSkinJoints(const std::vector<std::vector<std::string>>& boneNames, const std::string& path, ModelData& model, Diagnostics& out);

}  // namespace tessera::asset::detail
