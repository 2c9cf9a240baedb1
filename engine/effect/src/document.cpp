#include "tessera/effect/document.hpp"

#include "tessera/core/text.hpp"

namespace tessera::effect {

Node Node::scalar(std::string value, SourcePos pos, bool quoted) {
    Node n;
    n.mKind = Kind::Scalar;
    n.mText = std::move(value);
    n.mPos = std::move(pos);
    n.mQuoted = quoted;
    return n;
}

Node Node::sequence(SourcePos pos) {
    Node n;
    n.mKind = Kind::Sequence;
    n.mPos = std::move(pos);
    return n;
}

Node Node::map(SourcePos pos) {
    Node n;
    n.mKind = Kind::Map;
    n.mPos = std::move(pos);
    return n;
}

Node Node::null(SourcePos pos) {
    Node n;
    n.mPos = std::move(pos);
    return n;
}

const Node* Node::find(std::string_view key) const {
    for (std::size_t i = 0; i < mKeys.size(); ++i)
        if (mKeys[i].text() == key) return &mItems[i];
    return nullptr;
}

const char* Node::kindName(Kind kind) {
    switch (kind) {
        case Kind::Null: return "nothing";
        case Kind::Scalar: return "a value";
        case Kind::Sequence: return "a list";
        case Kind::Map: return "a mapping";
    }
    return "a value";
}

Result<Node> parseYaml(const std::string& path, std::string_view text);
Result<Node> parseJson(const std::string& path, std::string_view text);

Result<Node> parseDocument(const std::string& path, std::string_view text) {
    return endsWith(path, ".json") ? parseJson(path, text) : parseYaml(path, text);
}

Result<Node> loadDocument(const std::string& path, const std::string& displayPath) {
    const std::string shown = displayPath.empty() ? path : displayPath;
    const auto text = readTextFile(path);
    if (!text) return Result<Node>::failure({shown}, "cannot open file");
    return parseDocument(shown, *text);
}

}  // namespace tessera::effect
