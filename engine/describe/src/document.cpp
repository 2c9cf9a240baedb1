#include "tessera/describe/document.hpp"

#include <cstdlib>

#include "tessera/core/text.hpp"

namespace tessera::describe {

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

Node* Node::find(std::string_view key) {
    const int i = indexOf(key);
    return i < 0 ? nullptr : &mItems[static_cast<std::size_t>(i)];
}

int Node::indexOf(std::string_view key) const {
    for (std::size_t i = 0; i < mKeys.size(); ++i)
        if (mKeys[i].text() == key) return static_cast<int>(i);
    return -1;
}

bool Node::erase(std::string_view key) {
    const int i = indexOf(key);
    if (i < 0) return false;
    mKeys.erase(mKeys.begin() + i);
    mItems.erase(mItems.begin() + i);
    return true;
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

std::string quotedString(const std::string& text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '\n') {
            out += "\\n";
            continue;
        }
        out += c;
    }
    return out + "\"";
}

namespace {

bool plainNumber(const std::string& t) {
    if (t.empty()) return false;
    char* end = nullptr;
    (void)std::strtod(t.c_str(), &end);
    return end == t.c_str() + t.size() && t.find_first_of("xXnN") == std::string::npos;
}
}  // namespace

std::string toJsonText(const Node& node) {
    switch (node.kind()) {
        case Node::Kind::Null: return "null";
        case Node::Kind::Scalar: {
            const std::string& t = node.text();
            if (node.quoted()) return quotedString(t);
            if (t == "true" || t == "yes" || t == "on") return "true";
            if (t == "false" || t == "no" || t == "off") return "false";
            return plainNumber(t) ? t : quotedString(t);
        }
        case Node::Kind::Sequence: {
            std::string out = "[";
            for (std::size_t i = 0; i < node.size(); ++i) out += (i ? ", " : "") + toJsonText(node.items()[i]);
            return out + "]";
        }
        case Node::Kind::Map: {
            std::string out = "{";
            for (std::size_t i = 0; i < node.size(); ++i)
                out += (i ? ", " : "") + quotedString(node.keys()[i].text()) + ": " + toJsonText(node.items()[i]);
            return out + "}";
        }
    }
    return "null";
}

Result<Node> parseYaml(const std::string& path, std::string_view text);
Result<Node> parseJson(const std::string& path, std::string_view text);

Result<Node> parseDocument(const std::string& path, std::string_view text) {
    return endsWith(path, ".json") ? parseJson(path, text) : parseYaml(path, text);
}

Result<Node> loadDocument(const std::string& path, const std::string& displayPath) {
    const std::string shown = displayPath.empty() ? path : displayPath;
    std::string why;
    const auto text = readRegularFile(path, kMaxDescriptorBytes, why);
    if (!text) return Result<Node>::failure({shown}, "cannot read this descriptor: " + why);
    return parseDocument(shown, *text);
}

}  // namespace tessera::describe
