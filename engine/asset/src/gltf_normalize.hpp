#pragma once
// glTF documents rewritten into the form Assimp 5.2 and the engine's own readers take, before either reads them:
//   - buffer views compressed with EXT_meshopt_compression or KHR_meshopt_compression, decoded by meshoptimizer
//     (Debian's libmeshoptimizer, the library that wrote them) into a buffer of their own;
//   - vertex attributes quantized as KHR_mesh_quantization allows (integer positions, normals, tangents and texture
//     coordinates, normalized or not), turned into floats: Assimp 5.2 copies such elements byte for byte into floats;
//   - skins without inverseBindMatrices given identity matrices (optional in glTF; Assimp 5.2 crashes without).
// The rewritten document keeps every index (accessors, views, images, nodes) and the file's own buffers, so
// messages about it still name the file's elements.
#include <string>

#include "gltf_preflight.hpp"
#include "model_validate.hpp"
#include "tessera/core/diagnostic.hpp"

namespace tessera::asset::detail {

// A buffer view's or buffer's EXT_meshopt_compression or KHR_meshopt_compression object, or nullptr.
[[nodiscard]] const nlohmann::json* meshoptExtension(const nlohmann::json& object);
// A buffer those extensions mark as the fallback of compressed views (it may hold no data).
[[nodiscard]] bool isMeshoptFallback(const nlohmann::json& buffer);

// Decodes and dequantizes `doc.root` in place (see above). Returns false, with errors, for compressed data that
// cannot be decoded; true otherwise (`changed` says whether anything was rewritten).
bool normalizeGltf(const std::string& path, const std::string& contents, GltfJson& doc, const ModelFileScope& scope, bool& changed,
                   Diagnostics& out);

// Adds identity inverseBindMatrices to the skins without them; true when it added any.
bool addMissingInverseBindMatrices(GltfJson& doc);

// The file's bytes for `doc.root` as rewritten: its JSON text, or for a .glb the new JSON chunk before the file's
// binary chunk.
[[nodiscard]] std::string gltfBytes(const GltfJson& doc, const std::string& contents);

}  // namespace tessera::asset::detail
