#include "tessera/asset/model_import.hpp"

#include <cctype>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <system_error>

#include <assimp/DefaultIOSystem.h>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/anim.h>

#include "gltf_animation.hpp"
#include "gltf_document.hpp"
#include "gltf_preflight.hpp"
#include "gltf_normalize.hpp"
#include "model_deform.hpp"
#include "model_validate.hpp"
#include "obj_preflight.hpp"
#include "tessera/asset/image_data.hpp"
#include "tessera/asset/mesh_tangents.hpp"
#include "tessera/core/text.hpp"

namespace tessera::asset {

namespace fs = std::filesystem;

namespace {

// Post-processing runs only after validateRawScene has accepted the raw data (see model_validate.hpp).
// No aiProcess_FlipUVs: Assimp already gives every format the OBJ/OpenGL convention (v = 0 at the bottom
// of the image; it converts glTF's top-left origin), which is what effect::TextureCache expects when it
// flips ImageData's top-first rows on upload.
// Meshes stay in their nodes' space (no aiProcess_PreTransformVertices): the node tree is imported.
// No aiProcess_CalcTangentSpace: a mesh without the file's tangents gets MikkTSpace ones (generateTangents, as
// glTF says), which normal maps are baked against; Assimp's are per-vertex averages of unprojected face tangents.
constexpr unsigned kPostProcess = aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_SortByPType |
                                  aiProcess_FindDegenerates | aiProcess_FindInvalidData | aiProcess_GenSmoothNormals |
                                  aiProcess_JoinIdenticalVertices;

Result<ModelData> fail(const std::string& path, std::string message) {
    return Result<ModelData>::failure(SourcePos{path}, std::move(message));
}

std::string assimpError(const Assimp::Importer& importer) {
    std::string message = importer.GetErrorString();
    return message.empty() ? std::string("unknown reason") : message;
}

// Assimp opens files itself (.mtl libraries, glTF buffers, the file again): every open goes through the scope,
// so a model cannot make it read outside its folder and the asset roots, or block on a FIFO. Refusals are
// remembered for a warning (Assimp goes on without the file: an OBJ without its .mtl gets default materials).
class ScopedIOSystem : public Assimp::DefaultIOSystem {
public:
    explicit ScopedIOSystem(const detail::ModelFileScope& scope) : mScope(scope) {}
    bool Exists(const char* file) const override { return mScope.refuse(file).empty(); }
    // Assimp reads `bytes` instead of the file at `path` (a document the importer repaired).
    void replace(const std::string& path, std::string bytes) {
        mReplacedPath = path;
        mReplaced = std::move(bytes);
    }
    Assimp::IOStream* Open(const char* file, const char* mode) override {
        if (!mReplacedPath.empty() && fs::path(file).lexically_normal() == fs::path(mReplacedPath).lexically_normal())
            return new Assimp::MemoryIOStream(reinterpret_cast<const std::uint8_t*>(mReplaced.data()), mReplaced.size());
        if (const std::string why = mScope.refuse(file); !why.empty()) {
            if (std::find(mRefused.begin(), mRefused.end(), file) == mRefused.end()) mRefused.push_back("'" + std::string(file) + "', which " + why);
            return nullptr;
        }
        Assimp::IOStream* stream = Assimp::DefaultIOSystem::Open(file, mode);
        if (stream) mOpened.emplace_back(file);
        return stream;
    }
    [[nodiscard]] const std::vector<std::string>& refused() const { return mRefused; }
    [[nodiscard]] const std::vector<std::string>& opened() const { return mOpened; }

private:
    const detail::ModelFileScope& mScope;
    std::vector<std::string> mRefused;
    std::vector<std::string> mOpened;
    std::string mReplacedPath, mReplaced;
};

struct CheckedFile {
    std::string contents;
    std::optional<detail::GltfJson> gltf;
    Diagnostics warnings;  // what the checks said about a file they let through (extensions it uses, ...)
    bool rewritten = false;  // gltf->root differs from the file (decoded, dequantized, repaired: gltf_normalize.hpp)
};

// Checks that need only the file system and the bytes; errors when the file must not go on to Assimp.
std::optional<Diagnostics> checkFile(const std::string& path, const ModelImportLimits& limits, const detail::ModelFileScope& scope,
                                     CheckedFile& file) {
    Diagnostics out;
    const SourcePos pos{path};
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    if (!fs::exists(status)) out.error(pos, "cannot open model file (it does not exist)");
    else if (fs::is_directory(status)) out.error(pos, "cannot open model file (it is a directory)");
    else if (!fs::is_regular_file(status)) out.error(pos, "cannot open model file (it is a FIFO, device or socket, not a regular file)");
    else if (const std::uintmax_t size = fs::file_size(path, error); error)
        out.error(pos, "cannot read model file size: " + error.message());
    else if (size == 0) out.error(pos, "model file is empty");
    else if (size > limits.maxFileBytes)
        out.error(pos, "model file is " + std::to_string(size) + " bytes, over the limit of " +
                           std::to_string(limits.maxFileBytes));
    if (out.hasErrors()) return out;

    std::optional<std::string> contents = readTextFile(path);
    if (!contents) {
        out.error(pos, "cannot open model file (permission denied or unreadable)");
        return out;
    }
    file.contents = std::move(*contents);
    // Sniffed from the bytes, so a .glb renamed to .obj is still checked before Assimp's glTF reader sees it.
    if (const auto container = detail::sniffGltf(file.contents); container != detail::GltfContainer::None) {
        file.gltf = detail::preflightGltf(path, file.contents, container, std::uint64_t{limits.maxVertices} * 8, scope, out);
        if (file.gltf && detail::normalizeGltf(path, file.contents, *file.gltf, scope, file.rewritten, out))
            detail::checkAccessorValues(path, file.contents, *file.gltf, scope, out);
    } else if (detail::looksLikeObj(path)) {
        detail::preflightObj(path, file.contents, out);
    }
    if (out.hasErrors()) return out;
    file.warnings = std::move(out);
    return std::nullopt;
}

// Where the material libraries Assimp read (.mtl files) name each texture: the file, line and column of the
// name in its map_/bump/norm/disp/refl statement, so a texture that cannot be used is reported there.
using TextureSites = std::map<std::string, SourcePos>;
TextureSites materialLibrarySites(const std::vector<std::string>& opened) {
    TextureSites sites;
    for (const std::string& file : opened) {
        std::string ext = fs::path(file).extension().string();
        for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (ext != ".mtl") continue;
        const std::optional<std::string> text = readTextFile(file);
        if (!text) continue;
        std::size_t lineStart = 0;
        for (int line = 1; lineStart < text->size(); ++line) {
            std::size_t end = text->find('\n', lineStart);
            if (end == std::string::npos) end = text->size();
            std::string_view l(text->data() + lineStart, end - lineStart);
            while (!l.empty() && (l.back() == '\r' || l.back() == ' ' || l.back() == '\t')) l.remove_suffix(1);
            const std::size_t first = l.find_first_not_of(" \t");
            if (first != std::string_view::npos) {
                const std::string_view statement = l.substr(first, l.find_first_of(" \t", first) - first);
                const bool names = statement.rfind("map_", 0) == 0 || statement == "bump" || statement == "norm" || statement == "disp" ||
                                   statement == "refl";
                const std::size_t nameAt = l.find_last_of(" \t");
                if (names && nameAt != std::string_view::npos && nameAt > first) {
                    SourcePos pos{file};
                    pos.line = line;
                    pos.column = static_cast<int>(nameAt) + 2;
                    sites.emplace(std::string(l.substr(nameAt + 1)), pos);  // the first statement naming it
                }
            }
            lineStart = end + 1;
        }
    }
    return sites;
}

std::string resolveTexture(const fs::path& folder, const aiString& given, const std::string& materialName, const std::string& path,
                           const detail::ModelFileScope& scope, const TextureSites& sites, Diagnostics& warnings) {
    std::string name = given.C_Str();
    if (name.empty()) return {};
    if (name[0] == '*') {
        warnings.warning(SourcePos{path}, "material '" + materialName + "' uses embedded texture " + name +
                                              ", which is not supported; it is ignored");
        return {};
    }
    // Files written on Windows use backslashes, which are ordinary characters in POSIX names.
    for (char& c : name)
        if (c == '\\') c = '/';
    fs::path texture(name);
    if (texture.is_relative()) texture = folder / texture;
    const std::string resolved = texture.lexically_normal().string();
    // A texture that cannot be used is left out with a warning where it is named (the material draws without it),
    // not an error at the effect's texture parameter that failed the whole load (issue #39 case 20).
    const auto site = sites.find(given.C_Str());
    const SourcePos at = site != sites.end() ? site->second : SourcePos{path};
    const std::string named = "material '" + materialName + "' names texture '" + std::string(given.C_Str()) + "'";
    if (const std::string why = scope.refuse(resolved); !why.empty()) {
        warnings.warning(at, named + ", which " + why + " (looked for " + resolved + "); it is drawn without it");
        return {};
    }
    if (const std::string problem = imageFileProblem(resolved); !problem.empty()) {
        warnings.warning(at, named + ", but " + problem + " (" + resolved + "); it is drawn without it");
        return {};
    }
    return resolved;
}

std::string firstTexture(const aiMaterial& material, std::initializer_list<aiTextureType> types, const fs::path& folder,
                         const std::string& materialName, const std::string& path, const detail::ModelFileScope& scope, const TextureSites& sites,
                         Diagnostics& warnings) {
    for (aiTextureType type : types) {
        aiString texture;
        if (material.GetTextureCount(type) > 0 && material.GetTexture(type, 0, &texture) == AI_SUCCESS)
            return resolveTexture(folder, texture, materialName, path, scope, sites, warnings);
    }
    return {};
}

ModelMaterialTextures convertMaterial(const aiMaterial& material, unsigned index, const fs::path& folder, const std::string& path,
                                      const detail::ModelFileScope& scope, const TextureSites& sites, Diagnostics& warnings) {
    ModelMaterialTextures out;
    aiString name;
    out.name = material.Get(AI_MATKEY_NAME, name) == AI_SUCCESS && name.length > 0 ? std::string(name.C_Str())
                                                                                  : "material " + std::to_string(index);
    out.color = firstTexture(material, {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE}, folder, out.name, path, scope, sites, warnings);
    // OBJ files often put normal maps under map_bump, which Assimp reports as a height map.
    out.normal = firstTexture(material, {aiTextureType_NORMALS, aiTextureType_HEIGHT}, folder, out.name, path, scope, sites, warnings);
    out.ambientOcclusion =
        firstTexture(material, {aiTextureType_AMBIENT_OCCLUSION, aiTextureType_LIGHTMAP}, folder, out.name, path, scope, sites, warnings);
    out.roughness = firstTexture(material, {aiTextureType_DIFFUSE_ROUGHNESS}, folder, out.name, path, scope, sites, warnings);
    return out;
}

// One post-processed Assimp mesh into MeshData; adds an error when the data is unusable.
MeshData convertMesh(const aiMesh& mesh, unsigned index, const std::string& path, Diagnostics& out) {
    MeshData data;
    data.name = mesh.mName.length > 0 ? std::string(mesh.mName.C_Str()) : "mesh " + std::to_string(index);
    const std::string label = detail::meshLabel(mesh, index);
    const aiVector3D* uvs = mesh.mTextureCoords[0];
    const bool hasTangents = mesh.mTangents && mesh.mBitangents;
    // After aiProcess_SortByPType a mesh holds one kind of primitive: triangles, lines (glTF's loops and strips
    // arrive as line lists) or points.
    const unsigned corners = (mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) ? 3u : (mesh.mPrimitiveTypes & aiPrimitiveType_LINE) ? 2u : 1u;
    data.topology = corners == 3 ? Topology::Triangles : corners == 2 ? Topology::Lines : Topology::Points;
    data.hasNormals = corners == 3 || mesh.mNormals;
    data.vertices.resize(mesh.mNumVertices);
    std::size_t repairedNormals = 0;
    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
        Vertex& v = data.vertices[i];
        const aiVector3D& p = mesh.mVertices[i];
        v.position = {p.x, p.y, p.z};
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            out.error(SourcePos{path}, "model has a vertex with a non-finite coordinate (NaN or infinity) in " + label);
            return data;
        }
        if (mesh.mNormals) v.normal = {mesh.mNormals[i].x, mesh.mNormals[i].y, mesh.mNormals[i].z};
        if (uvs) v.uv = {uvs[i].x, uvs[i].y};
        if (!std::isfinite(v.uv.x) || !std::isfinite(v.uv.y)) v.uv = glm::vec2(0.0f);
        v.uv1 = v.uv;
        if (const aiVector3D* second = mesh.mTextureCoords[1]; second && std::isfinite(second[i].x) && std::isfinite(second[i].y))
            v.uv1 = {second[i].x, second[i].y};
        if (const aiColor4D* colors = mesh.mColors[0]) {
            const aiColor4D& c = colors[i];
            if (std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a)) v.color = {c.r, c.g, c.b, c.a};
        }
        if (hasTangents) {
            v.tangent = {mesh.mTangents[i].x, mesh.mTangents[i].y, mesh.mTangents[i].z};
            v.bitangent = {mesh.mBitangents[i].x, mesh.mBitangents[i].y, mesh.mBitangents[i].z};
        }
        if (!detail::repairTangentFrame(v, hasTangents) && data.hasNormals) ++repairedNormals;
    }
    if (repairedNormals > 0)
        out.warning(SourcePos{path}, std::to_string(repairedNormals) + " vertices of " + label +
                                         " have no usable normal; +Y is used instead");
    data.indices.reserve(static_cast<std::size_t>(mesh.mNumFaces) * corners);
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != corners) continue;
        for (unsigned k = 0; k < corners; ++k) {
            if (face.mIndices[k] >= mesh.mNumVertices) {
                out.error(SourcePos{path}, "model has a face index out of range in " + label);
                return data;
            }
            data.indices.push_back(face.mIndices[k]);
        }
    }
    return data;
}

// The node tree in pre-order (parents first), without recursion: hostile files nest deeply.
void convertNodes(const aiScene& scene, ModelData& model) {
    std::vector<std::pair<const aiNode*, int>> pending{{scene.mRootNode, -1}};
    while (!pending.empty()) {
        const auto [node, parent] = pending.back();
        pending.pop_back();
        ModelNode out;
        out.name = node->mName.C_Str();
        out.parent = parent;
        aiVector3D scaling, position;
        aiQuaternion rotation;
        node->mTransformation.Decompose(scaling, rotation, position);
        out.translation = {position.x, position.y, position.z};
        out.rotation = glm::normalize(glm::quat(rotation.w, rotation.x, rotation.y, rotation.z));
        out.scale = {scaling.x, scaling.y, scaling.z};
        for (unsigned i = 0; i < node->mNumMeshes; ++i) out.meshes.push_back(static_cast<int>(node->mMeshes[i]));
        const int self = static_cast<int>(model.nodes.size());
        model.nodes.push_back(std::move(out));
        for (unsigned i = node->mNumChildren; i-- > 0;)
            if (node->mChildren[i]) pending.emplace_back(node->mChildren[i], self);
    }
}

template <typename Key, typename Convert>
AnimationChannel channel(int node, AnimationChannel::Property property, const Key* keys, unsigned count, double ticksPerSecond,
                         Convert convert, const std::string& where, const std::string& path, Diagnostics& out) {
    AnimationChannel made;
    made.node = node;
    made.property = property;
    made.width = property == AnimationChannel::Property::Rotation ? 4 : 3;
    static constexpr const char* kNames[] = {"translation", "rotation", "scale"};
    for (unsigned k = 0; k < count; ++k) {
        const float t = static_cast<float>(keys[k].mTime / ticksPerSecond);
        const std::string key = where + " " + kNames[static_cast<int>(property)] + " key " + std::to_string(k);
        if (!std::isfinite(t)) {
            out.error(SourcePos{path}, "model " + key + " has a time that is not finite");
            return {};
        }
        if (!made.times.empty() && t < made.times.back()) continue;  // keys must increase
        const glm::vec4 value = convert(keys[k].mValue);
        if (const std::string why = detail::badKeyValue(property, &value.x, made.width); !why.empty()) {
            out.error(SourcePos{path}, "model " + key + " " + why);
            return {};
        }
        made.times.push_back(t);
        made.values.insert(made.values.end(), &value.x, &value.x + made.width);
    }
    return made;
}

void convertAnimations(const aiScene& scene, ModelData& model, const std::string& path, Diagnostics& diagnostics) {
    for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
        const aiAnimation& anim = *scene.mAnimations[a];
        ModelAnimation out;
        out.name = anim.mName.length > 0 ? std::string(anim.mName.C_Str()) : "animation " + std::to_string(a);
        const double tps = anim.mTicksPerSecond > 0.0 ? anim.mTicksPerSecond : 1.0;
        for (unsigned c = 0; c < anim.mNumChannels; ++c) {
            const aiNodeAnim& ch = *anim.mChannels[c];
            int node = -1;
            for (std::size_t n = 0; n < model.nodes.size() && node < 0; ++n)
                if (model.nodes[n].name == ch.mNodeName.C_Str()) node = static_cast<int>(n);
            if (node < 0) continue;
            auto vec = [](const aiVector3D& v) { return glm::vec4(v.x, v.y, v.z, 0.0f); };
            auto quat = [](const aiQuaternion& q) { return glm::vec4(q.x, q.y, q.z, q.w); };
            using P = AnimationChannel::Property;
            const std::string where = "animation '" + out.name + "' of node '" + model.nodes[static_cast<std::size_t>(node)].name + "':";
            for (AnimationChannel made : {channel(node, P::Translation, ch.mPositionKeys, ch.mNumPositionKeys, tps, vec, where, path, diagnostics),
                                          channel(node, P::Rotation, ch.mRotationKeys, ch.mNumRotationKeys, tps, quat, where, path, diagnostics),
                                          channel(node, P::Scale, ch.mScalingKeys, ch.mNumScalingKeys, tps, vec, where, path, diagnostics)}) {
                // A single key is how Assimp writes "not animated" for the other two properties of a channel.
                if (made.times.size() < 2) continue;
                out.duration = std::max(out.duration, made.times.back());
                made.prepare();
                out.channels.push_back(std::move(made));
            }
        }
        if (!out.channels.empty()) model.animations.push_back(std::move(out));
    }
}

// Formats without glTF's material model: the diffuse colour and map as base colour, the rest at glTF's defaults
// for a rough dielectric.
ModelMaterial basicMaterial(const aiMaterial& material, const ModelMaterialTextures& maps, unsigned index) {
    ModelMaterial out;
    out.name = maps.name;
    out.where = "material " + std::to_string(index);
    aiColor4D diffuse(1.0f, 1.0f, 1.0f, 1.0f);
    if (material.Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) == AI_SUCCESS)
        out.baseColor = glm::clamp(glm::vec4(diffuse.r, diffuse.g, diffuse.b, 1.0f), 0.0f, 1.0f);
    float opacity = 1.0f;
    if (material.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS && std::isfinite(opacity) && opacity < 1.0f) {
        out.baseColor.a = std::clamp(opacity, 0.0f, 1.0f);
        out.alphaMode = AlphaMode::Blend;
    }
    out.metallic = 0.0f;
    out.roughness = 0.8f;
    int twoSided = 0;
    out.doubleSided = material.Get(AI_MATKEY_TWOSIDED, twoSided) == AI_SUCCESS && twoSided != 0;
    out.baseColorTexture.image = maps.color;
    out.normalTexture.image = maps.normal;
    out.occlusionTexture.image = maps.ambientOcclusion;
    return out;
}

// A glTF scene's name; empty when it has none.
std::string gltfSceneName(const nlohmann::json& scene) {
    return scene.is_object() && scene.contains("name") && scene["name"].is_string() ? scene["name"].get<std::string>() : std::string();
}

}  // namespace

Result<ModelData> importModel(const std::string& path, const ModelImportLimits& limits) {
    CheckedFile file;
    const detail::ModelFileScope scope(path, limits.roots);
    if (std::optional<Diagnostics> problems = checkFile(path, limits, scope, file)) return Result<ModelData>(std::move(*problems));

    if (!limits.scene.empty()) {
        // Which of the file's scenes to import: Assimp reads the document's default, so the document says this one.
        if (!file.gltf) return fail(path, "a scene (" + limits.scene + ") can be chosen only in a glTF file");
        const nlohmann::json& scenes = file.gltf->root.contains("scenes") ? file.gltf->root["scenes"] : nlohmann::json::array();
        int chosen = -1;
        std::string names;
        for (std::size_t i = 0; scenes.is_array() && i < scenes.size(); ++i) {
            const std::string name = gltfSceneName(scenes[i]);
            if (name == limits.scene || std::to_string(i) == limits.scene) chosen = static_cast<int>(i);
            names += (names.empty() ? "" : ", ") + std::to_string(i) + (name.empty() ? "" : " '" + name + "'");
        }
        if (chosen < 0)
            return fail(path, "model has no scene '" + limits.scene + "' (" + (names.empty() ? std::string("it has none") : "it has " + names) + ")");
        file.gltf->root["scene"] = chosen;
        file.rewritten = true;
    }
    if (file.gltf) {
        // The scene Assimp will read (the document's default, else the first) must place something: Assimp 5.2 crashed
        // on a default scene without nodes beside one with nodes (fuzz_gltf, session 20).
        const nlohmann::json& root = file.gltf->root;
        const nlohmann::json& scenes = root.contains("scenes") && root["scenes"].is_array() ? root["scenes"] : nlohmann::json::array();
        const std::size_t drawn = root.contains("scene") && root["scene"].is_number_unsigned() ? root["scene"].get<std::size_t>() : 0;
        auto placesNodes = [&](std::size_t i) {
            return i < scenes.size() && scenes[i].is_object() && scenes[i].contains("nodes") && scenes[i]["nodes"].is_array() && !scenes[i]["nodes"].empty();
        };
        if (drawn < scenes.size() && !placesNodes(drawn)) {
            std::string others;
            for (std::size_t i = 0; i < scenes.size(); ++i)
                if (placesNodes(i)) {
                    const std::string name = gltfSceneName(scenes[i]);
                    others += (others.empty() ? "" : ", ") + std::string("scenes[") + std::to_string(i) + "]" + (name.empty() ? "" : " '" + name + "'");
                }
            return fail(path, "model contains no meshes: the scene it draws, scenes[" + std::to_string(drawn) + "], has no nodes" +
                                  (others.empty() ? std::string() : " (" + others + " has: choose it with model: {scene: ...})"));
        }
    }
    Assimp::Importer importer;
    auto* io = new ScopedIOSystem(scope);
    importer.SetIOHandler(io);  // owned by the importer from here
    if (file.gltf) {
        if (detail::addMissingInverseBindMatrices(*file.gltf)) file.rewritten = true;
        if (file.rewritten) io->replace(path, detail::gltfBytes(*file.gltf, file.contents));
    }
    importer.SetPropertyBool(AI_CONFIG_PP_FD_REMOVE, true);
    // Degenerate means two corners at one position. Assimp's area test (on unless turned off) compares a
    // triangle's absolute area with 1e-6, which drops every small triangle of a model built in metres.
    importer.SetPropertyBool(AI_CONFIG_PP_FD_CHECKAREA, false);
    const aiScene* raw = importer.ReadFile(path, 0);
    if (!raw) return fail(path, "cannot import model: " + assimpError(importer) + (io->refused().empty() ? "" : " (it names " + io->refused().front() + ")"));
    if ((raw->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || raw->mNumMeshes == 0)
        return fail(path, "model contains no meshes");
    // Validation as a separate step, so "no meshes" above gets a plain message instead of Assimp's.
    raw = importer.ApplyPostProcessing(aiProcess_ValidateDataStructure);
    if (!raw) return fail(path, "model is malformed: " + assimpError(importer));

    Diagnostics diagnostics = std::move(file.warnings);
    for (const std::string& refused : io->refused()) diagnostics.warning(SourcePos{path}, "the model names " + refused + "; it is not read");
    detail::validateRawScene(*raw, path, limits, diagnostics);
    if (diagnostics.hasErrors()) return Result<ModelData>(std::move(diagnostics));
    // The document's buffers, read once for the readers below (targets' attributes, animations).
    const detail::GltfBuffers buffers = file.gltf ? detail::gltfBuffers(path, file.contents, *file.gltf, scope) : detail::GltfBuffers{};
    // The importer's own scene, still raw: the targets' texture coordinates and colours join it before post-processing.
    if (file.gltf) detail::addGltfTargetAttributes(path, *file.gltf, buffers, *const_cast<aiScene*>(raw), diagnostics);

    const aiScene* scene = importer.ApplyPostProcessing(kPostProcess);
    if (!scene || !scene->mRootNode) return fail(path, "cannot process model: " + assimpError(importer));

    ModelData model;
    model.path = path;
    model.files.push_back(path);
    // Mesh indices stay Assimp's (nodes refer to them); meshes without triangles are left empty and unused.
    std::size_t totalVertices = 0;
    std::vector<std::vector<std::string>> boneNames(scene->mNumMeshes);
    model.meshSkins.resize(scene->mNumMeshes);
    for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
        const aiMesh& mesh = *scene->mMeshes[i];
        MeshData data;
        if ((mesh.mPrimitiveTypes & (aiPrimitiveType_TRIANGLE | aiPrimitiveType_POINT | aiPrimitiveType_LINE)) != 0) {
            data = convertMesh(mesh, i, path, diagnostics);
            detail::convertSkin(mesh, detail::meshLabel(mesh, i), path, data, model.meshSkins[i], boneNames[i], diagnostics);
            detail::convertMorphTargets(mesh, detail::meshLabel(mesh, i), path, data, diagnostics);
            if (!mesh.mTangents && mesh.mTextureCoords[0]) generateTangents(data);
            if (diagnostics.hasErrors()) return Result<ModelData>(std::move(diagnostics));
        }
        totalVertices += data.vertices.size();
        if (totalVertices > limits.maxVertices)
            return fail(path, "model has " + std::to_string(totalVertices) + " or more vertices, over the limit of " +
                                  std::to_string(limits.maxVertices));
        model.meshes.push_back(std::move(data));
        model.meshMaterial.push_back(static_cast<int>(mesh.mMaterialIndex));
    }
    if (std::none_of(model.meshes.begin(), model.meshes.end(), [](const MeshData& m) { return !m.indices.empty(); }))
        return fail(path, "model contains nothing to draw (no triangles, lines or points)");
    convertNodes(*scene, model);
    detail::resolveSkinJoints(boneNames, path, model, diagnostics);
    // Morph weights at rest as Assimp has them (a glTF document's own replace them below).
    for (ModelNode& node : model.nodes)
        for (int m : node.meshes)
            if (node.weights.empty() && m >= 0 && static_cast<unsigned>(m) < scene->mNumMeshes)
                for (unsigned t = 0; t < scene->mMeshes[m]->mNumAnimMeshes; ++t) node.weights.push_back(scene->mMeshes[m]->mAnimMeshes[t]->mWeight);
    // glTF's animations come from the document (below): Assimp 5.2 reads every sampler as LINEAR and drops weights.
    if (!file.gltf) convertAnimations(*scene, model, path, diagnostics);
    if (diagnostics.hasErrors()) return Result<ModelData>(std::move(diagnostics));

    // Validation guarantees material indices are in range, but a file with no materials at all is possible.
    for (int& material : model.meshMaterial)
        if (material < 0 || material >= static_cast<int>(scene->mNumMaterials)) material = -1;

    if (file.gltf) {
        model.gltf = true;
        detail::readGltfDocument(path, file.contents, *file.gltf, scope, model, diagnostics);
        const std::vector<int> gltfNode = detail::matchGltfNodes(*file.gltf, *scene->mRootNode, model.nodes.size());
        detail::attachGltfNodes(*file.gltf, gltfNode, model);
        detail::readGltfAnimations(path, *file.gltf, gltfNode, buffers, model, diagnostics);
        detail::readGltfInstances(path, *file.gltf, gltfNode, buffers, model, diagnostics);
        if (diagnostics.hasErrors()) return Result<ModelData>(std::move(diagnostics));
        // Assimp orders materials its own way (not the document's) and adds a default one: each of its materials
        // is matched to the first unclaimed document material with the same name and factors, else the same
        // name, else the same factors, else the same position. Files often repeat a material under one name
        // (2CylinderEngine: 34 materials, 8 names); repeats are equal, so the first unclaimed is as good as any.
        std::vector<int> toGltf(scene->mNumMaterials, -1);
        std::vector<bool> taken(model.pbrMaterials.size(), false);
        for (unsigned i = 0; i < scene->mNumMaterials; ++i) {
            const aiMaterial& ai = *scene->mMaterials[i];
            aiString name;
            const bool named = ai.Get(AI_MATKEY_NAME, name) == AI_SUCCESS && name.length > 0;
            aiColor4D base(1.0f, 1.0f, 1.0f, 1.0f);
            float metallic = 1.0f;
            float roughness = 1.0f;
            const bool factors = ai.Get(AI_MATKEY_BASE_COLOR, base) == AI_SUCCESS;
            ai.Get(AI_MATKEY_METALLIC_FACTOR, metallic);
            ai.Get(AI_MATKEY_ROUGHNESS_FACTOR, roughness);
            int best = -1;
            int bestScore = 0;
            for (std::size_t g = 0; g < model.pbrMaterials.size(); ++g) {
                if (taken[g]) continue;
                const ModelMaterial& m = model.pbrMaterials[g];
                const bool sameName = named && m.name == name.C_Str();
                const bool sameFactors = factors && glm::all(glm::equal(m.baseColor, glm::clamp(glm::vec4(base.r, base.g, base.b, base.a), 0.0f, 1.0f))) &&
                                         m.metallic == std::clamp(metallic, 0.0f, 1.0f) && m.roughness == std::clamp(roughness, 0.0f, 1.0f);
                const int score = (sameName ? 2 : 0) + (sameFactors ? 1 : 0);
                if (score > bestScore) {
                    bestScore = score;
                    best = static_cast<int>(g);
                }
            }
            if (best >= 0) {
                toGltf[i] = best;
                taken[static_cast<std::size_t>(best)] = true;
            }
        }
        for (unsigned i = 0; i < scene->mNumMaterials && i < taken.size(); ++i)
            if (toGltf[i] < 0 && !taken[i]) {
                toGltf[i] = static_cast<int>(i);
                taken[i] = true;
            }
        for (int& material : model.meshMaterial)
            if (material >= 0) material = toGltf[static_cast<std::size_t>(material)];
        detail::readGltfVariants(path, *file.gltf, model, diagnostics);
        for (const ModelMaterial& m : model.pbrMaterials)
            model.materials.push_back({m.name, m.baseColorTexture.image, m.normalTexture.image, m.occlusionTexture.image, {}});
    } else {
        const fs::path folder = fs::path(path).parent_path();
        const TextureSites sites = materialLibrarySites(io->opened());
        for (unsigned i = 0; i < scene->mNumMaterials; ++i)
            model.materials.push_back(convertMaterial(*scene->mMaterials[i], i, folder, path, scope, sites, diagnostics));
        for (unsigned i = 0; i < scene->mNumMaterials; ++i)
            model.pbrMaterials.push_back(basicMaterial(*scene->mMaterials[i], model.materials[i], i));
    }
    for (std::size_t i = 0; i < model.meshes.size(); ++i) {
        const int material = model.meshMaterial[i];
        if (material < 0 || model.meshes[i].vertices.empty()) continue;
        if (scene->mMeshes[i]->mColors[0]) model.pbrMaterials[static_cast<std::size_t>(material)].vertexColors = true;
    }
    return Result<ModelData>(std::move(model), std::move(diagnostics));
}

}  // namespace tessera::asset
