#pragma once
// parse -> resolve defaults -> validate, for effect descriptors. Pure: no GL, no file system beyond reading
// the descriptor itself (stage files are checked for existence by `validate` through the roots).
#include "tessera/asset/asset_roots.hpp"
#include "tessera/describe/document.hpp"
#include "tessera/describe/effect_desc.hpp"

namespace tessera::describe {

inline constexpr int kEffectSchemaVersion = 1;

[[nodiscard]] Result<EffectDesc> parseEffect(const Node& root);
// Checks references (stage files exist, texture files exist), ranges and stage combinations.
void validateEffect(const EffectDesc& effect, const asset::AssetRoots& roots, Diagnostics& diagnostics);
// Load, parse and validate in one go.
[[nodiscard]] Result<EffectDesc> loadEffect(const std::string& path, const asset::AssetRoots& roots);

// Shared by materials and pipelines: a parameter value of the given type from a node.
// Arrays (arraySize > 0) take a list of up to arraySize elements; missing ones are zero.
[[nodiscard]] std::optional<std::vector<float>> readParameterValue(const Node& node, ParamType type, Diagnostics& d, int arraySize = 0);
[[nodiscard]] std::optional<describe::RenderState> readRenderState(const Node& node, const describe::RenderState& base, Diagnostics& d);

}  // namespace tessera::describe
