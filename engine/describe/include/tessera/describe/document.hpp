#pragma once
// One document model for YAML and JSON files: every node keeps its source position, so every later
// diagnostic (schema, validation, GLSL contract) can point at the exact line and column.
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tessera/core/result.hpp"

namespace tessera::describe {

class Node {
public:
    enum class Kind { Null, Scalar, Sequence, Map };

    Node() = default;
    static Node scalar(std::string value, SourcePos pos, bool quoted = false);
    static Node sequence(SourcePos pos);
    static Node map(SourcePos pos);
    static Node null(SourcePos pos);

    [[nodiscard]] Kind kind() const { return mKind; }
    [[nodiscard]] bool isNull() const { return mKind == Kind::Null; }
    [[nodiscard]] bool isScalar() const { return mKind == Kind::Scalar; }
    [[nodiscard]] bool isSequence() const { return mKind == Kind::Sequence; }
    [[nodiscard]] bool isMap() const { return mKind == Kind::Map; }
    [[nodiscard]] const SourcePos& pos() const { return mPos; }
    [[nodiscard]] const std::string& text() const { return mText; }
    [[nodiscard]] bool quoted() const { return mQuoted; }

    // Sequence items, or map values in file order.
    [[nodiscard]] const std::vector<Node>& items() const { return mItems; }
    [[nodiscard]] std::size_t size() const { return mItems.size(); }
    // Map keys (parallel to items()), each with its own position.
    [[nodiscard]] const std::vector<Node>& keys() const { return mKeys; }
    [[nodiscard]] const Node* find(std::string_view key) const;
    [[nodiscard]] Node* find(std::string_view key);
    [[nodiscard]] int indexOf(std::string_view key) const;  // -1 when absent

    // Editing, for migrations and `extends:` merging; positions stay those of the file that wrote the value.
    [[nodiscard]] std::vector<Node>& items() { return mItems; }
    [[nodiscard]] std::vector<Node>& keys() { return mKeys; }
    void setText(std::string text) { mText = std::move(text); }
    void setPos(SourcePos pos) { mPos = std::move(pos); }
    bool erase(std::string_view key);

    void push(Node item) { mItems.push_back(std::move(item)); }
    void insert(Node key, Node value) {
        mKeys.push_back(std::move(key));
        mItems.push_back(std::move(value));
    }

    [[nodiscard]] static const char* kindName(Kind kind);

private:
    Kind mKind = Kind::Null;
    SourcePos mPos;
    std::string mText;
    bool mQuoted = false;
    std::vector<Node> mItems;
    std::vector<Node> mKeys;
};

// The node as JSON text (plain YAML scalars that read as numbers or booleans stay unquoted), e.g. to write a
// generated descriptor from pieces of another one.
[[nodiscard]] std::string toJsonText(const Node& node);
// `text` as a double-quoted string that JSON and YAML both read back as itself ('"', '\\' and newlines escaped).
[[nodiscard]] std::string quotedString(const std::string& text);

// Parses YAML or JSON, chosen by the path's extension (.json is JSON, anything else YAML). Syntax errors
// and duplicate keys come back as diagnostics with 1-based line and column.
[[nodiscard]] Result<Node> parseDocument(const std::string& path, std::string_view text);
// Reads and parses a file; a missing file is a diagnostic naming it.
[[nodiscard]] Result<Node> loadDocument(const std::string& path, const std::string& displayPath = {});

}  // namespace tessera::describe
