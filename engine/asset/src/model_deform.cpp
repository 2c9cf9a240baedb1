// Skins and morph targets from Assimp's post-processed meshes (model_deform.hpp).
#include "model_deform.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "gltf_animation.hpp"
#include "model_validate.hpp"

namespace tessera::asset::detail {

using Json = nlohmann::json;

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
void addGltfTargetAttributes(const std::string& path, const GltfJson& doc, const GltfBuffers& buffers, aiScene& raw, Diagnostics& out) {
    // The arrays read in place (value() would copy each).
    static const Json kNone = Json::array();
    const auto arrayOf = [](const Json& object, const char* key) -> const Json& {
        return object.is_object() && object.contains(key) && object[key].is_array() ? object[key] : kNone;
    };
    const Json& meshes = arrayOf(doc.root, "meshes");
    std::size_t primitiveCount = 0;
    for (const Json& mesh : meshes) primitiveCount += arrayOf(mesh, "primitives").size();
    bool hasTargets = false;
    for (const Json& mesh : meshes)
        for (const Json& primitive : arrayOf(mesh, "primitives"))
            for (const Json& target : arrayOf(primitive, "targets"))
                for (const char* semantic : {"TEXCOORD_0", "TEXCOORD_1", "COLOR_0"}) hasTargets = hasTargets || target.contains(semantic);
    if (!hasTargets) return;
    const SourcePos at = gltfPosition(path, doc, "\"targets\"");
    if (primitiveCount != raw.mNumMeshes) {
        out.warning(at, "the importer made " + std::to_string(raw.mNumMeshes) + " meshes of the file's " + std::to_string(primitiveCount) +
                            " primitives, so their TEXCOORD and COLOR morph targets cannot be matched; they keep their rest values");
        return;
    }
    unsigned k = 0;
    for (std::size_t m = 0; m < meshes.size(); ++m)
        for (const Json& primitive : arrayOf(meshes[m], "primitives")) {
            aiMesh& mesh = *raw.mMeshes[k++];
            const Json& targets = arrayOf(primitive, "targets");
            for (std::size_t t = 0; t < targets.size() && t < mesh.mNumAnimMeshes; ++t) {
                aiAnimMesh& target = *mesh.mAnimMeshes[t];
                const std::string where = "meshes[" + std::to_string(m) + "] target " + std::to_string(t);
                // glTF's v runs down the image; Assimp's (and the engine's) up: v' = 1 - v, so a displacement dv is -dv.
                for (unsigned set = 0; set < 2; ++set) {
                    const std::string semantic = "TEXCOORD_" + std::to_string(set);
                    if (!targets[t].contains(semantic)) continue;
                    std::string why;
                    const auto deltas = accessorValues(doc, targets[t][semantic].is_number_integer() ? targets[t][semantic].get<std::int64_t>() : -1, 2, buffers, why);
                    if (!deltas || deltas->size() != 2 * std::size_t{mesh.mNumVertices} || !mesh.mTextureCoords[set]) {
                        out.warning(at, where + "'s " + semantic + " displacement " + (deltas ? "has no base set to displace" : why) + "; it is left out");
                        continue;
                    }
                    // The target's own copy (freed with it by Assimp's aiAnimMesh), carried by post-processing as positions are.
                    if (!target.mTextureCoords[set]) target.mTextureCoords[set] = new aiVector3D[mesh.mNumVertices];
                    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
                        target.mTextureCoords[set][i].x = mesh.mTextureCoords[set][i].x + static_cast<float>((*deltas)[2 * i]);
                        target.mTextureCoords[set][i].y = mesh.mTextureCoords[set][i].y - static_cast<float>((*deltas)[2 * i + 1]);
                    }
                }
                if (targets[t].contains("COLOR_0")) {
                    const Json& accessor = targets[t]["COLOR_0"];
                    const std::int64_t index = accessor.is_number_integer() ? accessor.get<std::int64_t>() : -1;
                    const Json& info = index >= 0 && doc.root.contains("accessors") && static_cast<std::size_t>(index) < doc.root["accessors"].size()
                                           ? doc.root["accessors"][static_cast<std::size_t>(index)]
                                           : Json();
                    const int width = info.is_object() && info.value("type", "") == "VEC3" ? 3 : 4;
                    std::string why;
                    const auto deltas = accessorValues(doc, index, width, buffers, why);
                    if (!deltas || deltas->size() != static_cast<std::size_t>(width) * mesh.mNumVertices || !mesh.mColors[0]) {
                        out.warning(at, where + "'s COLOR_0 displacement " + (deltas ? "has no base colours to displace" : why) + "; it is left out");
                        continue;
                    }
                    if (!target.mColors[0]) target.mColors[0] = new aiColor4D[mesh.mNumVertices];
                    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
                        const double* d = deltas->data() + static_cast<std::size_t>(width) * i;
                        const aiColor4D& base = mesh.mColors[0][i];
                        target.mColors[0][i] = aiColor4D(base.r + static_cast<float>(d[0]), base.g + static_cast<float>(d[1]), base.b + static_cast<float>(d[2]),
                                                         base.a + (width == 4 ? static_cast<float>(d[3]) : 0.0f));
                    }
                }
            }
        }
}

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
        // Texture coordinates and colours (a glTF file's come from addGltfTargetAttributes): kept only where they move.
        for (unsigned set = 0; set < 2; ++set) {
            std::vector<glm::vec3> moved;
            if (!deltas(target.mTextureCoords[set], mesh.mTextureCoords[set], moved, "texture coordinate")) return;
            if (std::any_of(moved.begin(), moved.end(), [](const glm::vec3& d) { return d.x != 0.0f || d.y != 0.0f; })) {
                std::vector<glm::vec2>& into = set == 0 ? made.uv0 : made.uv1;
                into.reserve(moved.size());
                for (const glm::vec3& d : moved) into.emplace_back(d.x, d.y);
            }
        }
        if (target.mColors[0] && mesh.mColors[0]) {
            std::vector<glm::vec4> moved(mesh.mNumVertices);
            bool any = false;
            for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
                const aiColor4D d(target.mColors[0][i].r - mesh.mColors[0][i].r, target.mColors[0][i].g - mesh.mColors[0][i].g,
                                  target.mColors[0][i].b - mesh.mColors[0][i].b, target.mColors[0][i].a - mesh.mColors[0][i].a);
                if (!std::isfinite(d.r) || !std::isfinite(d.g) || !std::isfinite(d.b) || !std::isfinite(d.a)) {
                    out.error(SourcePos{path}, label + " has morph target " + std::to_string(t) + " with a colour displacement that is not finite");
                    return;
                }
                moved[i] = {d.r, d.g, d.b, d.a};
                any = any || moved[i] != glm::vec4(0.0f);
            }
            if (any) made.color = std::move(moved);
        }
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
