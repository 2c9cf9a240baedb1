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

namespace {
// The text of line `line` (1-based) and a caret under `column`, as a compiler shows a syntax error.
std::string lineWithCaret(std::string_view text, int line, int column) {
    std::size_t start = 0;
    for (int l = 1; l < line && start != std::string_view::npos; ++l) {
        start = text.find('\n', start);
        if (start != std::string_view::npos) ++start;
    }
    if (start == std::string_view::npos || start > text.size()) return {};
    std::size_t end = text.find('\n', start);
    std::string_view shown = text.substr(start, (end == std::string_view::npos ? text.size() : end) - start);
    if (!shown.empty() && shown.back() == '\r') shown.remove_suffix(1);
    if (shown.size() > 200) return {};  // a minified or binary line tells nothing
    for (const char c : shown)
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t') return {};  // a NUL or a lone carriage return: not printable as a line
    std::string caret;
    for (int c = 1; c < column && static_cast<std::size_t>(c) <= shown.size(); ++c) caret += shown[static_cast<std::size_t>(c - 1)] == '\t' ? '\t' : ' ';
    return std::string(shown) + "\n    " + caret + "^";
}
}  // namespace

Result<Node> parseDocument(const std::string& path, std::string_view text) {
    Result<Node> parsed = endsWith(path, ".json") ? parseJson(path, text) : parseYaml(path, text);
    if (parsed) return parsed;
    // Syntax errors show their line, as the GLSL path does (issue #38 defect 8).
    Diagnostics d;
    for (Diagnostic item : parsed.diagnostics().items()) {
        if (item.sourceLine.empty() && item.pos.file == path && item.pos.line > 0) item.sourceLine = lineWithCaret(text, item.pos.line, item.pos.column);
        d.add(std::move(item));
    }
    return d;
}

Result<Node> loadDocument(const std::string& path, const std::string& displayPath) {
    const std::string shown = displayPath.empty() ? path : displayPath;
    std::string why;
    const auto text = readRegularFile(path, kMaxDescriptorBytes, why);
    if (!text) return Result<Node>::failure({shown}, "cannot read this descriptor: " + why);
    return parseDocument(shown, *text);
}

}  // namespace tessera::describe
