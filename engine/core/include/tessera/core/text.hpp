#pragma once
// Small text utilities: files, lines, edit distance for "did you mean" suggestions.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tessera {

// Reads a whole file; nullopt when it cannot be opened.
[[nodiscard]] std::optional<std::string> readTextFile(const std::string& path);
// Writes atomically (temporary file + rename) so a crash never leaves a half-written file.
[[nodiscard]] bool writeFileAtomically(const std::string& path, std::string_view contents);

[[nodiscard]] std::vector<std::string_view> splitLines(std::string_view text);
// 1-based line of a text, "" when out of range.
[[nodiscard]] std::string lineOf(std::string_view text, int line);

[[nodiscard]] std::size_t editDistance(std::string_view a, std::string_view b);
// The candidate closest to `word`, when it is close enough to be a plausible typo.
[[nodiscard]] std::optional<std::string> nearest(std::string_view word, const std::vector<std::string>& candidates);
// "a, b, c"
[[nodiscard]] std::string joinList(const std::vector<std::string>& items, std::string_view separator = ", ");

[[nodiscard]] bool endsWith(std::string_view text, std::string_view suffix);
[[nodiscard]] bool startsWith(std::string_view text, std::string_view prefix);

}  // namespace tessera
