#pragma once
// Effect descriptors: parse -> defaults -> validate, each a function of its own, none touching GL.
//   parseEffect        the document's shape and value types, every written value with its position
//   applyEffectDefaults every value the file leaves out, in this one place
//   validateEffect     pure: ranges, stage combinations, cross-references, every pass variant resolved,
//                      checked against the device's capabilities given as a value
//   checkEffectFiles   the references to files (stages, default textures) against the asset roots
// readEffect runs the first three on a document, loadEffect all four on a file (with `extends` resolved).
#include "tessera/asset/asset_roots.hpp"
#include "tessera/describe/capabilities.hpp"
#include "tessera/describe/document.hpp"
#include "tessera/describe/effect_desc.hpp"

namespace tessera::describe {

inline constexpr int kEffectSchemaVersion = 1;

[[nodiscard]] Result<EffectDesc> parseEffect(const Node& root);
void applyEffectDefaults(EffectDesc& effect);
void validateEffect(const EffectDesc& effect, const Capabilities& capabilities, Diagnostics& diagnostics);
void checkEffectFiles(const EffectDesc& effect, const asset::AssetRoots& roots, Diagnostics& diagnostics);

[[nodiscard]] Result<EffectDesc> readEffect(const Node& root, const Capabilities& capabilities = {});
[[nodiscard]] Result<EffectDesc> loadEffect(const std::string& path, const asset::AssetRoots& roots, const Capabilities& capabilities = {});

// Shared by materials and pipelines: a parameter value of the given type from a node.
// Arrays (arraySize > 0) take a list of up to arraySize elements; missing ones are zero.
[[nodiscard]] std::optional<std::vector<float>> readParameterValue(const Node& node, ParamType type, Diagnostics& d, int arraySize = 0);
[[nodiscard]] std::optional<RenderStateOverride> readRenderState(const Node& node, Diagnostics& d);

}  // namespace tessera::describe
