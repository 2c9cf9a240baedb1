#pragma once
// Checks the element references of a Wavefront OBJ before Assimp reads it. Assimp fails on an out-of-range
// vertex index but silently drops the whole UV or normal channel when one texture-coordinate or normal
// index is out of range; here every such reference is reported with its line.
#include <string>

#include "tessera/core/diagnostic.hpp"

namespace tessera::asset::detail {

[[nodiscard]] bool looksLikeObj(const std::string& path);

void preflightObj(const std::string& path, const std::string& contents, Diagnostics& out);

}  // namespace tessera::asset::detail
