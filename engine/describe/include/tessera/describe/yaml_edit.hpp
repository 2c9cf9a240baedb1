#pragma once
// Structural edits of a hand-written YAML file by path, for saving what an artist changed in the editor:
// every byte the edit does not touch stays as it was (comments, blank lines, alignment, flow or block style).
//   set("camera.position", "[1, 2, 3]")         replaces the value where it is, in a flow or block mapping;
//   set("objects[2].transform.scale", "2")      inserts the key (and `transform:` if missing) into its mapping;
//   appendItem("objects", {{"name", "box"}...}) adds a mapping to a sequence, in the sequence's own style;
//   removeItem("objects", 3)                    takes the item's lines out.
// Positions come from the document model (engine/describe document.hpp), so only values it parsed are edited.
// After each edit the text is parsed again: an edit that would not parse is refused and the text kept.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tessera/core/result.hpp"
#include "tessera/describe/document.hpp"

namespace tessera::describe {

// One step of a path: a mapping key, or (index >= 0) a sequence item.
struct YamlPathStep {
    std::string key;
    int index = -1;
};

// "camera.fov", "objects[3].transform.position", "lights[0].shadow.size".
[[nodiscard]] Result<std::vector<YamlPathStep>> parseYamlPath(std::string_view path);

class YamlEditor {
public:
    // Parses `text` (as `displayPath`, which names it in messages). Fails as parseDocument fails.
    [[nodiscard]] static Result<YamlEditor> open(const std::string& displayPath, std::string text);

    [[nodiscard]] const std::string& text() const { return mText; }
    [[nodiscard]] const Node& root() const { return mRoot; }
    // The node at `path` ("objects[3].transform.position"), or null where the path leads nowhere.
    [[nodiscard]] const Node* find(std::string_view path) const;

    // Sets the value at `path` to `inlineValue` (YAML flow text: "0.5", "[1, 2, 3]", "{size: 512}", "true").
    // A missing last key, or missing parent mappings, are inserted; a missing sequence item is an error.
    [[nodiscard]] Diagnostics set(std::string_view path, std::string_view inlineValue);
    // Appends a mapping of (key, inline value) pairs to the sequence at `path`: "- key: value" lines in a
    // block sequence, "{key: value, ...}" in a flow one.
    [[nodiscard]] Diagnostics appendItem(std::string_view path, const std::vector<std::pair<std::string, std::string>>& entries);
    // Removes item `index` of the sequence at `path` (its lines in a block sequence, its text in a flow one).
    [[nodiscard]] Diagnostics removeItem(std::string_view path, std::size_t index);

private:
    YamlEditor() = default;
    // Replaces [begin, end) of the text with `with` and parses the result; on failure nothing changes.
    Diagnostics replace(std::size_t begin, std::size_t end, std::string_view with, std::string_view what);
    [[nodiscard]] std::size_t offsetOf(const SourcePos& pos) const;
    // One past the last character of `node`'s text; `inFlow`: it is inside a flow collection.
    [[nodiscard]] std::size_t endOf(const Node& node, bool inFlow) const;
    [[nodiscard]] bool isFlow(const Node& collection) const;
    [[nodiscard]] std::size_t lineEnd(std::size_t offset) const;  // index of the '\n' ending that line (or size)
    [[nodiscard]] std::size_t lineStart(std::size_t offset) const;

    std::string mDisplayPath;
    std::string mText;
    Node mRoot;
    std::vector<std::size_t> mLineStarts;
};

}  // namespace tessera::describe
