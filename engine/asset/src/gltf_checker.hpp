#pragma once
// Shared pieces of the glTF preflight (gltf_preflight.hpp): the error collector and what has been learnt
// about the document so far, which later checks use to validate references.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "json_locate.hpp"
#include "model_validate.hpp"
#include "tessera/core/diagnostic.hpp"

namespace tessera::asset::detail::gltf {

using Json = nlohmann::json;
namespace fs = std::filesystem;

inline constexpr std::size_t kMaxErrors = 20;  // one broken array can produce thousands of identical errors
inline constexpr std::size_t kMaxNodeDepth = 1000;  // real files nest nodes tens deep; Assimp's recursive reader overflowed at 20 000
inline constexpr std::size_t kMaxSkinJoints = 4096;  // real rigs have tens to hundreds; Assimp compares every bone name with every other
inline constexpr std::uint64_t kMaxAnimationValues = std::uint64_t{1} << 24;  // sampler output values per file: 16.7M rotations are 256 MiB of keys
inline constexpr std::uint64_t kMaxBufferBytes = std::uint64_t{1} << 30;  // Assimp reads a buffer whole: 5 GiB took 24 s and 5 GB

struct AccessorInfo {
    std::string type;
    std::uint64_t componentType = 0;
    std::uint64_t count = 0;
};

class Checker {
public:
    Checker(const std::string& path, Diagnostics& out) : mPath(path), mOut(out) {}

    // The JSON text once known (a .glb's JSON chunk): errors are then positioned at the element they name
    // ("glTF node 4 ..." at nodes[4]'s line and column).
    void setText(std::string_view text) { mText = text; }
    void error(const std::string& message) {
        ++mErrors;
        if (mErrors <= kMaxErrors) mOut.error(gltfMessagePosition(mPath, mText, message), message);
        if (mErrors == kMaxErrors + 1) mOut.error(SourcePos{mPath}, "too many glTF errors; stopped reporting");
    }
    [[nodiscard]] bool failed() const { return mErrors > 0; }

    // The array under `key`, or an empty one when absent. Elements that are not objects are reported.
    std::vector<const Json*> objects(const Json& parent, const char* key, const std::string& where) {
        std::vector<const Json*> items;
        if (!parent.contains(key)) return items;
        const Json& value = parent[key];
        if (!value.is_array()) {
            error(where + "'" + key + "' is not an array");
            return items;
        }
        for (std::size_t i = 0; i < value.size(); ++i) {
            if (!value[i].is_object()) {
                error(where + "'" + key + "'[" + std::to_string(i) + "] is not an object");
                items.push_back(&kEmpty);
            } else {
                items.push_back(&value[i]);
            }
        }
        return items;
    }

    // An unsigned integer property; nullopt when absent (no error) or invalid (error).
    std::optional<std::uint64_t> unsignedValue(const Json& object, const char* key, const std::string& what) {
        if (!object.contains(key)) return std::nullopt;
        const Json& value = object[key];
        if (!value.is_number_unsigned() && !(value.is_number_integer() && value.get<std::int64_t>() >= 0)) {
            error(what + " has a '" + key + "' that is not a non-negative integer");
            return std::nullopt;
        }
        return value.get<std::uint64_t>();
    }

    // An index into an array of `size` items; reports a dangling reference.
    std::optional<std::uint64_t> reference(const Json& object, const char* key, std::size_t size,
                                           const std::string& what, const char* target) {
        const std::optional<std::uint64_t> index = unsignedValue(object, key, what);
        if (index && *index >= size) {
            error(what + " refers to " + target + " " + std::to_string(*index) + ", but the file has " +
                  std::to_string(size));
            return std::nullopt;
        }
        return index;
    }

    void finiteNumbers(const Json& object, const char* key, std::size_t expected, const std::string& what) {
        if (!object.contains(key)) return;
        const Json& value = object[key];
        bool ok = value.is_array() && value.size() == expected;
        if (ok)
            for (const Json& number : value) ok = ok && number.is_number() && std::isfinite(number.get<double>());
        if (!ok) error(what + " has a '" + key + "' that is not " + std::to_string(expected) + " finite numbers");
    }

private:
    static inline const Json kEmpty = Json::object();
    const std::string& mPath;
    std::string_view mText;
    Diagnostics& mOut;
    std::size_t mErrors = 0;
};

struct Document {
    const Json& root;
    fs::path folder;
    const ModelFileScope& scope;
    std::optional<std::uint64_t> binaryChunkBytes;  // .glb only
    std::uint64_t maxElements = 0;
    std::vector<std::uint64_t> bufferBytes;
    std::vector<std::uint64_t> viewBytes;
    std::vector<std::uint64_t> viewStride;  // 0 = tightly packed
    std::vector<AccessorInfo> accessors;
};

// Mesh primitives (attribute types and counts), the node forest, skins, animations, textures, materials.
void checkMeshes(Checker& check, Document& doc);
void checkNodes(Checker& check, Document& doc);
// Cameras: a far plane not beyond the near one (Assimp refuses the file in its own words otherwise).
void checkCameras(Checker& check, Document& doc);
void checkSkinsAndAnimations(Checker& check, Document& doc);

}  // namespace tessera::asset::detail::gltf
