#pragma once
// Where a value of a JSON document sits in its text, for positioned messages about documents parsed without
// positions (nlohmann::json keeps none): the line and column of the value a JSON pointer names, found by
// scanning the text (strings and nesting honoured, linear in the bytes before it).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tessera/core/diagnostic.hpp"

namespace tessera::asset::detail {

// Byte offset of the value at `tokens` (object keys and array indices, "/nodes/3/matrix" as {"nodes", "3",
// "matrix"}); a member is found at its key. nullopt where the text has no such value.
[[nodiscard]] std::optional<std::size_t> jsonOffset(std::string_view text, const std::vector<std::string>& tokens);

// 1-based line and column of byte `offset`, as editors count.
void lineAndColumn(std::string_view text, std::size_t offset, int& line, int& column);

// The subject a glTF message starts with, as pointer tokens: "glTF node 4 ..." -> {nodes, 4}, "glTF mesh 0
// primitive 2 morph target 1 ..." -> {meshes, 0, primitives, 2, targets, 1}, "glTF animation 1 channel 0 ..."
// -> {animations, 1, channels, 0}, "meshes[0].primitives[1]: ..." -> {meshes, 0, primitives, 1}. Empty when the
// message names no element.
[[nodiscard]] std::vector<std::string> gltfSubject(std::string_view message);

// `file` at the subject of `message` in `text` (the JSON, or a .glb's JSON chunk), or `file` alone.
[[nodiscard]] SourcePos gltfMessagePosition(const std::string& file, std::string_view text, std::string_view message);

}  // namespace tessera::asset::detail
