#pragma once
// The glTF extensions the engine knows, what it does with each, and the spec's rule for the ones it does not
// implement: an `extensionsRequired` entry is an error (the file cannot be shown as meant), an `extensionsUsed` one
// a warning that says what will look different.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "tessera/core/diagnostic.hpp"

namespace tessera::asset::detail {

// What the engine does without an extension it does not implement ("" for one it implements); nullptr for a name
// it does not know.
[[nodiscard]] const char* gltfExtensionShortfall(std::string_view name);

// Errors for `extensionsRequired` entries the engine does not implement, warnings for `extensionsUsed` ones, each at
// its entry in `text` (the JSON, or a .glb's JSON chunk). Returns false when there were errors.
bool checkGltfExtensions(const std::string& path, std::string_view text, const nlohmann::json& root, Diagnostics& out);

}  // namespace tessera::asset::detail
