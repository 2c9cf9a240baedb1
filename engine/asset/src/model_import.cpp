#include "tessera/asset/model_import.hpp"

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <system_error>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "gltf_preflight.hpp"
#include "model_validate.hpp"
#include "obj_preflight.hpp"
#include "tessera/core/text.hpp"

namespace tessera::asset {

namespace fs = std::filesystem;

namespace {

// Post-processing runs only after validateRawScene has accepted the raw data (see model_validate.hpp).
// No aiProcess_FlipUVs: Assimp already gives every format the OBJ/OpenGL convention (v = 0 at the bottom
// of the image; it converts glTF's top-left origin), which is what effect::TextureCache expects when it
// flips ImageData's top-first rows on upload.
constexpr unsigned kPostProcess = aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_SortByPType |
                                  aiProcess_FindDegenerates | aiProcess_FindInvalidData |
                                  aiProcess_PreTransformVertices | aiProcess_GenSmoothNormals |
                                  aiProcess_CalcTangentSpace | aiProcess_JoinIdenticalVertices;

Result<ModelData> fail(const std::string& path, std::string message) {
    return Result<ModelData>::failure(SourcePos{path}, std::move(message));
}

std::string assimpError(const Assimp::Importer& importer) {
    std::string message = importer.GetErrorString();
    return message.empty() ? std::string("unknown reason") : message;
}

// Checks that need only the file system and the bytes; nullopt when the file may go on to Assimp.
std::optional<Diagnostics> checkFile(const std::string& path, const ModelImportLimits& limits) {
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

    const std::optional<std::string> contents = readTextFile(path);
    if (!contents) {
        out.error(pos, "cannot open model file (permission denied or unreadable)");
        return out;
    }
    // Sniffed from the bytes, so a .glb renamed to .obj is still checked before Assimp's glTF reader sees it.
    if (const auto container = detail::sniffGltf(*contents); container != detail::GltfContainer::None)
        detail::preflightGltf(path, *contents, container, std::uint64_t{limits.maxVertices} * 8, out);
    else if (detail::looksLikeObj(path))
        detail::preflightObj(path, *contents, out);
    if (out.hasErrors()) return out;
    return std::nullopt;
}

std::string resolveTexture(const fs::path& folder, const aiString& given, const std::string& materialName,
                           const std::string& path, Diagnostics& warnings) {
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
    std::error_code error;
    if (!fs::is_regular_file(resolved, error))
        warnings.warning(SourcePos{path}, "material '" + materialName + "' names texture '" + std::string(given.C_Str()) +
                                              "', which does not exist (looked for " + resolved + ")");
    return resolved;
}

std::string firstTexture(const aiMaterial& material, std::initializer_list<aiTextureType> types, const fs::path& folder,
                         const std::string& materialName, const std::string& path, Diagnostics& warnings) {
    for (aiTextureType type : types) {
        aiString texture;
        if (material.GetTextureCount(type) > 0 && material.GetTexture(type, 0, &texture) == AI_SUCCESS)
            return resolveTexture(folder, texture, materialName, path, warnings);
    }
    return {};
}

ModelMaterialTextures convertMaterial(const aiMaterial& material, unsigned index, const fs::path& folder,
                                      const std::string& path, Diagnostics& warnings) {
    ModelMaterialTextures out;
    aiString name;
    out.name = material.Get(AI_MATKEY_NAME, name) == AI_SUCCESS && name.length > 0 ? std::string(name.C_Str())
                                                                                  : "material " + std::to_string(index);
    out.color = firstTexture(material, {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE}, folder, out.name, path, warnings);
    // OBJ files often put normal maps under map_bump, which Assimp reports as a height map.
    out.normal = firstTexture(material, {aiTextureType_NORMALS, aiTextureType_HEIGHT}, folder, out.name, path, warnings);
    out.ambientOcclusion =
        firstTexture(material, {aiTextureType_AMBIENT_OCCLUSION, aiTextureType_LIGHTMAP}, folder, out.name, path, warnings);
    out.roughness = firstTexture(material, {aiTextureType_DIFFUSE_ROUGHNESS}, folder, out.name, path, warnings);
    return out;
}

// One post-processed Assimp mesh into MeshData; adds an error when the data is unusable.
MeshData convertMesh(const aiMesh& mesh, unsigned index, const std::string& path, Diagnostics& out) {
    MeshData data;
    data.name = mesh.mName.length > 0 ? std::string(mesh.mName.C_Str()) : "mesh " + std::to_string(index);
    const std::string label = detail::meshLabel(mesh, index);
    const aiVector3D* uvs = mesh.mTextureCoords[0];
    const bool hasTangents = mesh.mTangents && mesh.mBitangents;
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
        if (!detail::repairTangentFrame(v, hasTangents)) ++repairedNormals;
    }
    if (repairedNormals > 0)
        out.warning(SourcePos{path}, std::to_string(repairedNormals) + " vertices of " + label +
                                         " have no usable normal; +Y is used instead");
    data.indices.reserve(static_cast<std::size_t>(mesh.mNumFaces) * 3);
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines left by sorting; we draw triangles only
        for (unsigned k = 0; k < 3; ++k) {
            if (face.mIndices[k] >= mesh.mNumVertices) {
                out.error(SourcePos{path}, "model has a face index out of range in " + label);
                return data;
            }
            data.indices.push_back(face.mIndices[k]);
        }
    }
    return data;
}

}  // namespace

Result<ModelData> importModel(const std::string& path, const ModelImportLimits& limits) {
    if (std::optional<Diagnostics> problems = checkFile(path, limits)) return Result<ModelData>(std::move(*problems));

    Assimp::Importer importer;
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    importer.SetPropertyBool(AI_CONFIG_PP_FD_REMOVE, true);
    const aiScene* raw = importer.ReadFile(path, 0);
    if (!raw) return fail(path, "cannot import model: " + assimpError(importer));
    if ((raw->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || raw->mNumMeshes == 0)
        return fail(path, "model contains no meshes");
    // Validation as a separate step, so "no meshes" above gets a plain message instead of Assimp's.
    raw = importer.ApplyPostProcessing(aiProcess_ValidateDataStructure);
    if (!raw) return fail(path, "model is malformed: " + assimpError(importer));

    Diagnostics diagnostics;
    detail::validateRawScene(*raw, path, limits, diagnostics);
    if (diagnostics.hasErrors()) return Result<ModelData>(std::move(diagnostics));

    const aiScene* scene = importer.ApplyPostProcessing(kPostProcess);
    if (!scene) return fail(path, "cannot process model: " + assimpError(importer));

    ModelData model;
    std::size_t totalVertices = 0;
    for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
        const aiMesh& mesh = *scene->mMeshes[i];
        if ((mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
        MeshData data = convertMesh(mesh, i, path, diagnostics);
        if (diagnostics.hasErrors()) return Result<ModelData>(std::move(diagnostics));
        if (data.indices.empty()) continue;
        totalVertices += data.vertices.size();
        if (totalVertices > limits.maxVertices)
            return fail(path, "model has " + std::to_string(totalVertices) + " or more vertices, over the limit of " +
                                  std::to_string(limits.maxVertices));
        model.meshes.push_back(std::move(data));
        model.meshMaterial.push_back(static_cast<int>(mesh.mMaterialIndex));
    }
    if (model.meshes.empty()) return fail(path, "model contains no triangles");

    const fs::path folder = fs::path(path).parent_path();
    for (unsigned i = 0; i < scene->mNumMaterials; ++i)
        model.materials.push_back(convertMaterial(*scene->mMaterials[i], i, folder, path, diagnostics));
    // Validation guarantees material indices are in range, but a file with no materials at all is possible.
    for (int& material : model.meshMaterial)
        if (material < 0 || static_cast<std::size_t>(material) >= model.materials.size()) material = -1;
    return Result<ModelData>(std::move(model), std::move(diagnostics));
}

}  // namespace tessera::asset
