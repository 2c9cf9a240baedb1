#pragma once
// Small text utilities: files, lines, edit distance for "did you mean" suggestions.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tessera {

// Reads a whole file; nullopt when it cannot be opened.
[[nodiscard]] std::optional<std::string> readTextFile(const std::string& path);

// Input limits (issue #20): what a file of each kind may weigh before anything reads it.
inline constexpr std::size_t kMaxDescriptorBytes = 16u << 20;  // effect, material, pipeline, scene
inline constexpr std::size_t kMaxShaderBytes = 4u << 20;       // one stage or include
inline constexpr std::size_t kMaxImageFileBytes = 512u << 20;  // PNG, JPEG, HDR...

// Whether anything is at `path`, never throwing: a name too long, a loop of links or no permission count as nothing
// there (std::filesystem::exists(path) throws on those, and paths here come from user files).
[[nodiscard]] bool pathExists(const std::string& path) noexcept;
// Empty for a regular file; else why it is not one ("it does not exist", "it is a FIFO, not a regular file", ...).
[[nodiscard]] std::string notARegularFile(const std::string& path);
// Reads a whole regular file of at most `maxBytes`; nullopt with `why` ("it does not exist", "it is a FIFO,
// not a regular file", "it is 300 MiB, over the 16 MiB limit", ...) otherwise. Never opens a FIFO, device or
// directory, so it cannot block or read forever.
[[nodiscard]] std::optional<std::string> readRegularFile(const std::string& path, std::size_t maxBytes, std::string& why);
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
