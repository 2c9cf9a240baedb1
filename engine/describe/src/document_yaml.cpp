// YAML through yaml-cpp. Its marks are 0-based; ours are 1-based.
#include <algorithm>
#include <optional>
#include <set>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "tessera/describe/document.hpp"

namespace tessera::describe {

namespace {

SourcePos position(const std::string& path, const YAML::Mark& mark) {
    if (mark.line < 0) return {path};
    return {path, mark.line + 1, mark.column + 1};
}

// A document may hold at most this many values once YAML's aliases are expanded (a "billion laughs" file
// names a few nodes and expands to gigabytes): a million, or one a byte of the file when that is more (a value
// written out takes at least two bytes, so a file without aliases never reaches it; a generated scene of 100 000
// objects naming its meshes and materials by alias holds 1.5 million values in 9 MB).
constexpr std::size_t kMinValueLimit = 1'000'000;

class Converter {
public:
    Converter(const std::string& path, Diagnostics& diagnostics, std::size_t bytes)
        : mPath(path), mDiagnostics(diagnostics), mMaxValues(std::max(kMinValueLimit, bytes)) {}

    Node convert(const YAML::Node& node) {
        const SourcePos pos = position(mPath, node.Mark());
        if (mStopped) return Node::null(pos);
        if (++mValues > mMaxValues) {
            mDiagnostics.error(pos, "the document expands to more than " + std::to_string(mMaxValues) +
                                        " values (YAML aliases repeat what they name); no descriptor is this large");
            mStopped = true;
            return Node::null(pos);
        }
        switch (node.Type()) {
            case YAML::NodeType::Undefined:
            case YAML::NodeType::Null: return Node::null(pos);
            case YAML::NodeType::Scalar: return Node::scalar(node.Scalar(), pos, node.Tag() == "!");
            case YAML::NodeType::Sequence:
            case YAML::NodeType::Map: break;
        }
        // An alias inside the node it names (`&a [*a]`) makes the document a cycle.
        for (const YAML::Node& open : mOpen)
            if (open.is(node)) {
                mDiagnostics.error(pos, "a YAML alias refers to a node that contains it (the document would be infinite)");
                mStopped = true;
                return Node::null(pos);
            }
        mOpen.push_back(node);
        Node out = node.IsSequence() ? sequence(node, pos) : map(node, pos);
        mOpen.pop_back();
        return out;
    }

private:
    Node sequence(const YAML::Node& node, const SourcePos& pos) {
        Node out = Node::sequence(pos);
        for (const auto& item : node) {
            out.push(convert(item));
            if (mStopped) break;
        }
        return out;
    }

    Node map(const YAML::Node& node, const SourcePos& pos) {
        Node out = Node::map(pos);
        std::set<std::string> seen;
        for (const auto& entry : node) {
            Node key = convert(entry.first);
            if (mStopped) break;
            if (!key.isScalar()) {
                mDiagnostics.error(key.pos(), "mapping keys must be plain names");
                continue;
            }
            if (!seen.insert(key.text()).second) {
                mDiagnostics.error(key.pos(), "duplicate key '" + key.text() + "'");
                continue;
            }
            Node value = convert(entry.second);
            out.insert(std::move(key), std::move(value));
            if (mStopped) break;
        }
        return out;
    }

    const std::string& mPath;
    Diagnostics& mDiagnostics;
    std::vector<YAML::Node> mOpen;  // the sequences and maps being converted, outermost first
    std::size_t mValues = 0;
    std::size_t mMaxValues;
    bool mStopped = false;
};

// yaml-cpp's messages in the words of what to fix; others pass through after "YAML syntax error: ".
std::string yamlMessage(const std::string& msg) {
    if (msg == "bad file") return "the YAML reader gave up on the document (it nests too deeply, or is not text)";
    if (msg == "illegal map value")
        return "unexpected ':' here (check the indentation above, or quote a value that contains ': ')";
    if (msg == "end of map flow not found") return "a '{' mapping is not closed with '}'";
    if (msg == "end of map not found") return "this line's indentation matches no mapping above it (indent it as its siblings are)";
    if (msg == "end of sequence flow not found") return "a '[' list is not closed with ']'";
    if (msg.rfind("unknown escape character: ", 0) == 0)
        return "unknown escape '\\" + msg.substr(26) + "' in a double-quoted string (use single quotes to keep backslashes)";
    return "YAML syntax error: " + msg;
}

SourcePos positionAt(const std::string& path, std::string_view text, std::size_t offset) {
    SourcePos pos{path};
    pos.line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
    const std::size_t lineStart = text.rfind('\n', offset == 0 ? 0 : offset - 1);
    pos.column = static_cast<int>(offset - (lineStart == std::string_view::npos || offset == 0 ? 0 : lineStart + 1)) + 1;
    return pos;
}

// The innermost '[' or '{' before `end` that no bracket closes (quoted text and comments skipped), or nullopt.
std::optional<std::size_t> unclosedBracket(std::string_view text, std::size_t end) {
    std::vector<std::size_t> open;
    char quote = 0;
    for (std::size_t i = 0; i < std::min(end, text.size()); ++i) {
        const char c = text[i];
        if (quote) {
            if (c == '\\' && quote == '"') ++i;
            else if (c == quote) quote = 0;
            continue;
        }
        if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\n')) {
            const std::size_t eol = text.find('\n', i);
            i = eol == std::string_view::npos ? text.size() : eol;
            continue;
        }
        if ((c == '"' || c == '\'') && (i == 0 || std::string_view(" \t\n[{,:").find(text[i - 1]) != std::string_view::npos)) quote = c;
        else if (c == '[' || c == '{') open.push_back(i);
        else if ((c == ']' || c == '}') && !open.empty()) open.pop_back();
    }
    if (open.empty()) return std::nullopt;
    return open.back();
}

}  // namespace

Result<Node> parseYaml(const std::string& path, std::string_view text) {
    Diagnostics diagnostics;
    // Bytes yaml-cpp reports only as a puzzling syntax error somewhere after them.
    if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
        diagnostics.error(positionAt(path, text, nul), "the file contains a NUL byte here (binary data, or saved as UTF-16?)");
        return diagnostics;
    }
    for (std::size_t cr = text.find('\r'); cr != std::string_view::npos; cr = text.find('\r', cr + 1))
        if (cr + 1 >= text.size() || text[cr + 1] != '\n') {
            diagnostics.error(positionAt(path, text, cr), "this line ends with a lone carriage return (classic Mac line endings); save the file with LF or CRLF");
            return diagnostics;
        }
    try {
        const YAML::Node root = YAML::Load(std::string(text));
        Node out = Converter(path, diagnostics, text.size()).convert(root);
        if (diagnostics.hasErrors()) return diagnostics;
        return out;
    } catch (const YAML::Exception& e) {
        // e.msg is the message without yaml-cpp's own "line N, column M" prefix. An unclosed bracket is noticed
        // lines later (where the reader gives up): the message points at the bracket that was opened.
        if (e.msg == "end of sequence flow not found" || e.msg == "end of map flow not found") {
            if (const auto opened = unclosedBracket(text, e.mark.pos >= 0 ? static_cast<std::size_t>(e.mark.pos) : text.size())) {
                const SourcePos noticed = position(path, e.mark);
                diagnostics.error(positionAt(path, text, *opened),
                                  std::string(text[*opened] == '[' ? "this '[' list is not closed with ']'" : "this '{' mapping is not closed with '}'") +
                                      " (the reader gave up at " + std::to_string(noticed.line) + ":" + std::to_string(noticed.column) + ")");
                return diagnostics;
            }
        }
        diagnostics.error(position(path, e.mark), yamlMessage(e.msg));
        return diagnostics;
    }
}

}  // namespace tessera::describe
