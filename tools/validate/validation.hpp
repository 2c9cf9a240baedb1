#pragma once
// What tools/validate checks besides compiling: each descriptor against its published JSON Schema
// (schemas/KIND.schema.json, picked by the file's `schema:` version), and the loaders' own parse and
// validate steps without a GL context. A library so the unit tests check exactly what the tool checks.
#include <string>

#include <nlohmann/json.hpp>

#include "tessera/asset/asset_roots.hpp"
#include "tessera/core/result.hpp"
#include "tessera/describe/capabilities.hpp"

namespace tessera::tools {

// Model: a model file (.gltf, .glb, .obj, ...), checked by the importer and built as the model viewer shows it.
enum class FileKind { Effect, Material, Pipeline, Scene, Model, Unknown };

[[nodiscard]] FileKind kindOf(const std::string& path);
[[nodiscard]] const char* kindName(FileKind kind);  // "effect", "material", ...
[[nodiscard]] int currentSchemaVersion(FileKind kind);

// The file as written (no migration, no `extends` merge) against the schema its `schema:` key names (nothing
// for a model).
[[nodiscard]] Diagnostics checkAgainstSchema(const std::string& path, const asset::AssetRoots& roots);
// The description chain (engine/describe: document, parse, defaults, pure validation against the given
// capabilities), no GL: what a file's problems are before anything is built. The engine's build runs the
// same chain first.
struct Description {
    Diagnostics diagnostics;
    bool abstract = false;  // `abstract: true` (after `extends`): a base, never built on its own
};
[[nodiscard]] Description describeFile(const std::string& path, const asset::AssetRoots& roots, const describe::Capabilities& capabilities = {});
// `first`, then the diagnostics of `second` that `first` does not already hold (the build repeats the chain's
// warnings).
[[nodiscard]] Diagnostics mergeNew(const Diagnostics& first, const Diagnostics& second);

// The loader's diagnostics, then the schema's that the loader did not report at the same position (so a
// problem both find is printed once, in the loader's words).
[[nodiscard]] Diagnostics combineDiagnostics(const Diagnostics& schema, const Diagnostics& loader);

// {file, line, column, severity, message, related: [...], inherited_from: [...]}
[[nodiscard]] nlohmann::json toJson(const Diagnostic& d);

}  // namespace tessera::tools
