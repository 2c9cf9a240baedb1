#pragma once
// Checks a glTF 2 document (.gltf text or .glb container) before Assimp sees it. Assimp trusts counts,
// offsets and accessor types in the file, so a hostile file can make it read past a buffer or allocate
// gigabytes; here every reference and every byte range is checked against what actually exists.
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "tessera/core/diagnostic.hpp"

namespace tessera::asset::detail {
class ModelFileScope;
}

namespace tessera::asset::detail {

enum class GltfContainer { None, Text, Binary };

// What kind of glTF the bytes look like, from their content (not the extension, which can lie).
[[nodiscard]] GltfContainer sniffGltf(const std::string& contents);

// The parsed document, for reading what Assimp does not pass on (materials' samplers, lights' ranges, ...).
struct GltfJson {
    nlohmann::json root;
    std::string_view text;            // the JSON text (inside the file's bytes), for positions in messages
    std::size_t binaryOffset = 0;     // .glb: where the binary chunk's data starts in the file's bytes
    std::size_t binaryBytes = 0;
    bool hasBinary = false;
};

// The file a glTF URI (not a data URI) names, relative to the model's folder: percent-decoded, '\\' read as '/',
// lexically normal. The preflight and the engine's own reader both resolve URIs through it, so the file one checks is
// the file the other reads (issue #39 case 10).
[[nodiscard]] std::string gltfUriFile(const std::string& folder, const std::string& uri);

// Bytes of one component of a glTF componentType (5120-5126; 0 for any other), and components of an accessor type
// ("VEC3": 3; 0 for an unknown one).
[[nodiscard]] int gltfComponentSize(std::uint64_t componentType);
[[nodiscard]] int gltfComponentCount(const std::string& type);

// Adds errors naming `path` for everything that would make the import unsafe. `maxElements` bounds every
// accessor's element count; buffer files must be ones `scope` lets the model read. Returns the document when it
// has no errors.
std::optional<GltfJson> preflightGltf(const std::string& path, const std::string& contents, GltfContainer container,
                                      std::uint64_t maxElements, const ModelFileScope& scope, Diagnostics& out);

}  // namespace tessera::asset::detail
