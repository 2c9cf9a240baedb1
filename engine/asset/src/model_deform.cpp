// Skins and morph targets from Assimp's post-processed meshes (model_deform.hpp).
#include "model_deform.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "model_validate.hpp"

namespace tessera::asset::detail {

// A skinned mesh's influences per vertex (its eight largest, normalised to sum to one) and its bones' inverse bind
// matrices; the joints' nodes are found by name once the node tree is read (resolveSkinJoints).
void convertSkin(const aiMesh& mesh, const std::string& label, const std::string& path, MeshData& data, ModelSkin& skin,
                 std::vector<std::string>& boneNames, Diagnostics& out) {
    if (mesh.mNumBones == 0 || data.vertices.empty()) return;
    if (mesh.mNumBones > 65535) {
        out.error(SourcePos{path}, label + " has " + std::to_string(mesh.mNumBones) + " joints; a skinned mesh may have at most 65535");
        return;
    }
    std::vector<std::vector<std::pair<float, std::uint16_t>>> influences(data.vertices.size());
    for (unsigned b = 0; b < mesh.mNumBones; ++b) {
        const aiBone& bone = *mesh.mBones[b];
        boneNames.emplace_back(bone.mName.C_Str());
        const aiMatrix4x4& m = bone.mOffsetMatrix;  // row-major
        skin.inverseBind.push_back(glm::transpose(glm::mat4(m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4)));
        for (unsigned w = 0; w < bone.mNumWeights; ++w) {
            const aiVertexWeight& vw = bone.mWeights[w];
            if (vw.mVertexId < influences.size() && std::isfinite(vw.mWeight) && vw.mWeight > 0.0f)
                influences[vw.mVertexId].emplace_back(vw.mWeight, static_cast<std::uint16_t>(b));
        }
    }
    for (const glm::mat4& ibm : skin.inverseBind)
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(ibm[c][r])) {
                    out.error(SourcePos{path}, label + " has an inverse bind matrix that is not finite");
                    return;
                }
    data.skin.resize(data.vertices.size());
    skin.jointBounds.assign(mesh.mNumBones, Bounds{glm::vec3(1e30f), glm::vec3(-1e30f)});
    std::size_t unweighted = 0, over = 0;
    for (std::size_t v = 0; v < influences.size(); ++v) {
        auto& list = influences[v];
        std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
        if (list.size() > 8) {
            ++over;
            list.resize(8);
        }
        float sum = 0.0f;
        for (const auto& [w, j] : list) sum += w;
        if (list.empty() || sum <= 0.0f) {
            ++unweighted;  // drawn where it is at rest, as by a joint that never moves
            skin.unweightedBounds.min = glm::min(skin.unweightedBounds.min, data.vertices[v].position);
            skin.unweightedBounds.max = glm::max(skin.unweightedBounds.max, data.vertices[v].position);
            continue;
        }
        SkinInfluences& out = data.skin[v];
        skin.influences += list.size();
        for (std::size_t i = 0; i < list.size(); ++i) {
            out.joints[i / 4][static_cast<int>(i % 4)] = list[i].second;
            out.weights[i / 4][static_cast<int>(i % 4)] = list[i].first / sum;
            Bounds& b = skin.jointBounds[list[i].second];
            b.min = glm::min(b.min, data.vertices[v].position);
            b.max = glm::max(b.max, data.vertices[v].position);
        }
    }
    if (over > 0)
        out.warning(SourcePos{path}, std::to_string(over) + " vertices of " + label + " have more than 8 joint influences; the 8 largest are kept");
    if (unweighted > 0)
        out.warning(SourcePos{path}, std::to_string(unweighted) + " vertices of " + label + " have no joint weight; they stay in their bind pose");
}

// Morph targets as displacements from the base mesh (Assimp stores each as the displaced mesh; post-processing keeps
// them in step with the base vertices).
void convertMorphTargets(const aiMesh& mesh, const std::string& label, const std::string& path, MeshData& data, Diagnostics& out) {
    if (mesh.mNumAnimMeshes == 0 || data.vertices.empty()) return;
    for (unsigned t = 0; t < mesh.mNumAnimMeshes; ++t) {
        const aiAnimMesh& target = *mesh.mAnimMeshes[t];
        if (target.mNumVertices != mesh.mNumVertices) {
            out.error(SourcePos{path}, label + " has morph target " + std::to_string(t) + " of " + std::to_string(target.mNumVertices) +
                                           " vertices for a mesh of " + std::to_string(mesh.mNumVertices));
            return;
        }
        MorphTarget made;
        auto deltas = [&](const aiVector3D* moved, const aiVector3D* base, std::vector<glm::vec3>& into, const char* what) {
            if (!moved || !base) return true;
            into.resize(mesh.mNumVertices);
            for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
                const aiVector3D d = moved[i] - base[i];
                if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z) || std::abs(d.x) > detail::kMaxCoordinate ||
                    std::abs(d.y) > detail::kMaxCoordinate || std::abs(d.z) > detail::kMaxCoordinate) {
                    out.error(SourcePos{path}, label + " has morph target " + std::to_string(t) + " with a " + what + " displacement that is not finite or beyond 1e12");
                    return false;
                }
                into[i] = {d.x, d.y, d.z};
            }
            return true;
        };
        if (!deltas(target.mVertices, mesh.mVertices, made.position, "position") || !deltas(target.mNormals, mesh.mNormals, made.normal, "normal") ||
            !deltas(target.mTangents, mesh.mTangents, made.tangent, "tangent"))
            return;
        for (std::size_t i = 0; i < made.position.size(); ++i) {
            const glm::vec3& d = made.position[i];
            made.lowest = glm::min(made.lowest, d), made.highest = glm::max(made.highest, d);
            if (d != glm::vec3(0.0f)) made.moved.push_back(static_cast<std::uint32_t>(i));
        }
        data.morphTargets.push_back(std::move(made));
    }
}

// The node of each joint (by the bone's name, which Assimp takes from the joint's node).
void resolveSkinJoints(const std::vector<std::vector<std::string>>& boneNames, const std::string& path, ModelData& model, Diagnostics& out) {
    std::map<std::string, int> byName;
    for (std::size_t n = model.nodes.size(); n-- > 0;) byName[model.nodes[n].name] = static_cast<int>(n);  // the first of a name wins
    for (std::size_t m = 0; m < boneNames.size(); ++m)
        for (const std::string& name : boneNames[m]) {
            const auto it = byName.find(name);
            if (it == byName.end()) {
                out.error(SourcePos{path}, "mesh '" + model.meshes[m].name + "' is skinned to a joint '" + name + "' that is no node of the model");
                return;
            }
            model.meshSkins[m].joints.push_back(it->second);
        }
}

}  // namespace tessera::asset::detail
