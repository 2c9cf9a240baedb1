#include "model_validate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include <filesystem>

#include <assimp/scene.h>

#include "tessera/core/text.hpp"

namespace tessera::asset::detail {

namespace {

std::string scientific(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value);
    return text;
}

bool finite(const aiVector3D& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Largest |coordinate| of a mesh, or a negative value when some coordinate is not finite.
double largestCoordinate(const aiMesh& mesh) {
    double largest = 0.0;
    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
        const aiVector3D& p = mesh.mVertices[i];
        if (!finite(p)) return -1.0;
        largest = std::max({largest, std::fabs(double(p.x)), std::fabs(double(p.y)), std::fabs(double(p.z))});
    }
    return largest;
}

bool allFinite(const aiVector3D* values, unsigned count) {
    if (!values) return true;
    for (unsigned i = 0; i < count; ++i)
        if (!finite(values[i])) return false;
    return true;
}

void checkMesh(const aiMesh& mesh, unsigned index, double largest, const std::string& path, Diagnostics& out) {
    const SourcePos pos{path};
    const std::string label = meshLabel(mesh, index);
    if (largest < 0.0)
        out.error(pos, "model has a vertex with a non-finite coordinate (NaN or infinity) in " + label);
    else if (largest > kMaxCoordinate)
        out.error(pos, "model has a vertex coordinate of magnitude " + scientific(largest) + " in " + label +
                           " (the limit is 1e12)");
    if (!allFinite(mesh.mNormals, mesh.mNumVertices))
        out.error(pos, "model has a non-finite normal (NaN or infinity) in " + label);
    if (!allFinite(mesh.mTangents, mesh.mNumVertices) || !allFinite(mesh.mBitangents, mesh.mNumVertices))
        out.error(pos, "model has a non-finite tangent (NaN or infinity) in " + label);
    for (unsigned channel = 0; channel < AI_MAX_NUMBER_OF_TEXTURECOORDS; ++channel)
        if (!allFinite(mesh.mTextureCoords[channel], mesh.mNumVertices)) {
            out.error(pos, "model has a non-finite texture coordinate (NaN or infinity) in " + label);
            break;
        }
}

// Bound on |M * p| for |p| components <= extent: the max absolute row sum times extent plus the translation.
double transformedExtent(const aiMatrix4x4& m, double extent) {
    double bound = 0.0;
    const ai_real* rows[3] = {m[0], m[1], m[2]};
    for (const ai_real* row : rows)
        bound = std::max(bound, (std::fabs(row[0]) + std::fabs(row[1]) + std::fabs(row[2])) * extent + std::fabs(row[3]));
    return bound;
}

bool finiteMatrix(const aiMatrix4x4& m) {
    for (unsigned r = 0; r < 4; ++r)
        for (unsigned c = 0; c < 4; ++c)
            if (!std::isfinite(m[r][c])) return false;
    return true;
}

// Walks the node tree without recursion (a hostile file can nest nodes deeply), checking the transforms that
// pre-transforming will bake into the vertices and counting vertices once per instance.
void checkNodes(const aiScene& scene, const std::vector<double>& largest, const std::string& path,
                const ModelImportLimits& limits, Diagnostics& out) {
    if (!scene.mRootNode) return;
    const SourcePos pos{path};
    std::vector<std::pair<const aiNode*, aiMatrix4x4>> pending{{scene.mRootNode, scene.mRootNode->mTransformation}};
    std::size_t visited = 0;
    std::uint64_t instancedVertices = 0;
    while (!pending.empty()) {
        auto [node, world] = pending.back();
        pending.pop_back();
        if (++visited > kMaxNodes) {
            out.error(pos, "model has more than " + std::to_string(kMaxNodes) + " nodes");
            return;
        }
        const std::string nodeLabel = "node '" + std::string(node->mName.C_Str()) + "'";
        if (!finiteMatrix(world)) {
            out.error(pos, "model has a non-finite transform (NaN or infinity) at " + nodeLabel);
            return;
        }
        for (unsigned i = 0; i < node->mNumMeshes; ++i) {
            const unsigned meshIndex = node->mMeshes[i];
            if (meshIndex >= scene.mNumMeshes) continue;  // validation already reported it
            instancedVertices += scene.mMeshes[meshIndex]->mNumVertices;
            if (largest[meshIndex] >= 0.0 && transformedExtent(world, largest[meshIndex]) > kMaxCoordinate) {
                out.error(pos, "model " + nodeLabel + " moves " + meshLabel(*scene.mMeshes[meshIndex], meshIndex) +
                                   " beyond the coordinate limit of 1e12");
                return;
            }
        }
        if (instancedVertices > limits.maxVertices) {
            out.error(pos, "model has " + std::to_string(instancedVertices) + " or more vertices once instances are expanded, over the limit of " +
                               std::to_string(limits.maxVertices));
            return;
        }
        for (unsigned i = 0; i < node->mNumChildren; ++i)
            if (node->mChildren[i]) pending.emplace_back(node->mChildren[i], world * node->mChildren[i]->mTransformation);
    }
}

glm::vec3 anyPerpendicular(const glm::vec3& n) {
    // Cross with the axis least aligned with n so the result is never close to zero length.
    const glm::vec3 axis = std::fabs(n.y) < 0.9f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
    return glm::normalize(glm::cross(axis, n));
}

// What Assimp's FindDegenerates does to a mesh's faces (AI_CONFIG_PP_FD_REMOVE on, the area test off): a corner
// at the same position as an earlier one is removed (in polygons of more than 4 corners only when adjacent);
// a face left with fewer than 3 corners is dropped, one that keeps 3 or more is repaired.
struct DegenerateCount {
    std::size_t dropped = 0;
    std::size_t repaired = 0;
};

DegenerateCount degenerateFaces(const aiMesh& mesh) {
    DegenerateCount count;
    if (!mesh.mFaces || !mesh.mVertices) return count;
    std::vector<unsigned> corners;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices < 3 || !face.mIndices) continue;
        corners.assign(face.mIndices, face.mIndices + face.mNumIndices);
        const bool polygon = corners.size() > 4;
        bool removed = false;
        for (std::size_t i = 0; i < corners.size(); ++i)
            for (std::size_t t = i + 1; t < (polygon ? std::min(corners.size(), i + 2) : corners.size());) {
                const bool same = corners[i] < mesh.mNumVertices && corners[t] < mesh.mNumVertices &&
                                  mesh.mVertices[corners[i]] == mesh.mVertices[corners[t]];
                if (!same) {
                    ++t;
                    continue;
                }
                corners.erase(corners.begin() + static_cast<std::ptrdiff_t>(t));
                removed = true;
            }
        if (removed) ++(corners.size() < 3 ? count.dropped : count.repaired);
    }
    return count;
}

}  // namespace

ModelFileScope::ModelFileScope(const std::string& modelPath, const AssetRoots* roots)
    : mFolder(std::filesystem::absolute(std::filesystem::path(modelPath)).lexically_normal().parent_path().string()), mRoots(roots) {}

bool ModelFileScope::mayName(const std::string& file) const {
    return AssetRoots::inside(file, mFolder) || (mRoots && mRoots->contains(file));
}

std::string ModelFileScope::refuse(const std::string& file) const {
    if (!mayName(file))
        return "is outside the model's folder " + mFolder + (mRoots ? " and the asset roots (allow its folder with --allow-root DIR)" : "");
    const std::string why = notARegularFile(file);
    return why.empty() ? why : why.substr(3);  // "it is a FIFO..." -> "is a FIFO..."
}

std::string meshLabel(const aiMesh& mesh, unsigned index) {
    if (mesh.mName.length > 0) return "mesh '" + std::string(mesh.mName.C_Str()) + "'";
    return "mesh " + std::to_string(index);
}

void validateRawScene(const aiScene& scene, const std::string& path, const ModelImportLimits& limits, Diagnostics& out) {
    const SourcePos pos{path};
    if (scene.mNumMeshes == 0 || !scene.mMeshes) {
        out.error(pos, "model contains no meshes");
        return;
    }
    bool anySurface = false;
    for (unsigned i = 0; i < scene.mNumMeshes; ++i)
        anySurface = anySurface || (scene.mMeshes[i]->mPrimitiveTypes & (aiPrimitiveType_TRIANGLE | aiPrimitiveType_POLYGON | aiPrimitiveType_LINE | aiPrimitiveType_POINT)) != 0;
    if (!anySurface) {
        out.error(pos, "model contains nothing to draw (no triangles, polygons, lines or points)");
        return;
    }
    std::uint64_t totalVertices = 0;
    std::vector<double> largest(scene.mNumMeshes, 0.0);
    for (unsigned i = 0; i < scene.mNumMeshes; ++i) {
        const aiMesh& mesh = *scene.mMeshes[i];
        totalVertices += mesh.mNumVertices;
        if (totalVertices > limits.maxVertices) {
            out.error(pos, "model has " + std::to_string(totalVertices) + " or more vertices, over the limit of " +
                               std::to_string(limits.maxVertices));
            return;
        }
        largest[i] = largestCoordinate(mesh);
        checkMesh(mesh, i, largest[i], path, out);
        const DegenerateCount degenerate = degenerateFaces(mesh);
        if (degenerate.dropped > 0)
            out.warning(pos, meshLabel(mesh, i) + ": " + std::to_string(degenerate.dropped) + " of " + std::to_string(mesh.mNumFaces) +
                                 " faces have two corners at one position and are dropped");
        if (degenerate.repaired > 0)
            out.warning(pos, meshLabel(mesh, i) + ": " + std::to_string(degenerate.repaired) + " of " + std::to_string(mesh.mNumFaces) +
                                 " faces repeat a corner's position; the repeated corner is removed");
    }
    if (out.hasErrors()) return;
    checkNodes(scene, largest, path, limits, out);
}

bool repairTangentFrame(Vertex& vertex, bool hasTangents) {
    bool normalOk = finite(vertex.normal) && glm::dot(vertex.normal, vertex.normal) > 1e-20f;
    const glm::vec3 n = normalOk ? glm::normalize(vertex.normal) : glm::vec3(0.0f, 1.0f, 0.0f);
    glm::vec3 t(0.0f);
    bool tangentOk = false;
    if (hasTangents && finite(vertex.tangent)) {
        t = vertex.tangent - n * glm::dot(n, vertex.tangent);
        const float length = glm::length(t);
        tangentOk = std::isfinite(length) && length > 1e-6f;
        if (tangentOk) t /= length;
    }
    if (!tangentOk) t = anyPerpendicular(n);
    // Mirrored UVs flip the bitangent; keep the file's handedness so normal maps are not inverted there.
    float handedness = 1.0f;
    if (tangentOk && finite(vertex.bitangent) && glm::dot(glm::cross(n, t), vertex.bitangent) < 0.0f) handedness = -1.0f;
    vertex.normal = n;
    vertex.tangent = t;
    vertex.bitangent = glm::cross(n, t) * handedness;
    return normalOk;
}

}  // namespace tessera::asset::detail
