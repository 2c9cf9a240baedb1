#pragma once
// Checks on Assimp's data that keep hostile files from reaching code that assumes sane input: Assimp's
// post-processing sorts vertices by position (NaN breaks the ordering std::sort relies on) and bakes node
// transforms into vertices (a huge scale overflows to infinity).
#include <string>

#include "tessera/asset/asset_roots.hpp"
#include "tessera/asset/mesh_data.hpp"
#include "tessera/asset/model_import.hpp"
#include "tessera/core/diagnostic.hpp"

struct aiScene;
struct aiMesh;

namespace tessera::asset::detail {

// Coordinates past this lose all precision in float and overflow when multiplied in cross products.
inline constexpr double kMaxCoordinate = 1.0e12;
// A node graph this large is not a model anyone renders; walking it would only burn time.
inline constexpr std::size_t kMaxNodes = 1'000'000;

// The files a model may make the importer read (buffers, images, .mtl): regular files in the model's folder or
// below it, or inside the asset roots when the importer was given them.
class ModelFileScope {
public:
    ModelFileScope(const std::string& modelPath, const AssetRoots* roots);
    // Empty when `file` may be read; else why not, to follow "'<uri>', which ": "does not exist", "is a FIFO, not
    // a regular file", "is outside the model's folder ...".
    [[nodiscard]] std::string refuse(const std::string& file) const;
    // Whether the model may name `file` at all (its folder or the roots), whatever is there.
    [[nodiscard]] bool mayName(const std::string& file) const;

private:
    std::string mFolder;
    const AssetRoots* mRoots;
};

[[nodiscard]] std::string meshLabel(const aiMesh& mesh, unsigned index);

// The scene as Assimp read it, before any post-processing step runs. Faces Assimp's FindDegenerates will drop
// (two corners at one position) are warned about per mesh.
void validateRawScene(const aiScene& scene, const std::string& path, const ModelImportLimits& limits, Diagnostics& out);

// Makes normal, tangent and bitangent an orthonormal frame, keeping the bitangent's handedness. Builds an
// arbitrary tangent when there is none (no UVs) or it is degenerate. Returns false when the normal itself was
// unusable and had to be replaced.
bool repairTangentFrame(Vertex& vertex, bool hasTangents);

}  // namespace tessera::asset::detail
