#include <limits>
#include "tessera/describe/schema_reader.hpp"

#include <charconv>
#include <cmath>

#include "tessera/core/text.hpp"

namespace tessera::describe {

MapReader::MapReader(const Node& node, Diagnostics& diagnostics, std::string context, std::vector<std::string> allowedKeys)
    : mNode(node), mDiagnostics(diagnostics), mContext(std::move(context)), mAllowed(std::move(allowedKeys)) {
    mValid = node.isMap();
    if (!mValid) mDiagnostics.error(node.pos(), mContext + " must be a mapping of keys to values, found " + Node::kindName(node.kind()));
}

MapReader::~MapReader() { finish(); }

const Node* MapReader::optional(const std::string& key) { return mValid ? mNode.find(key) : nullptr; }

const Node* MapReader::required(const std::string& key) {
    const Node* found = optional(key);
    if (!found && mValid) mDiagnostics.error(mNode.pos(), mContext + " is missing the required key '" + key + "'");
    return found;
}

void MapReader::finish() {
    if (mFinished || !mValid) return;
    mFinished = true;
    for (const Node& key : mNode.keys()) {
        bool known = false;
        for (const std::string& allowed : mAllowed) known = known || allowed == key.text();
        if (known) continue;
        std::string message = "unknown key '" + key.text() + "' in " + mContext;
        if (const auto suggestion = nearest(key.text(), mAllowed)) message += " (did you mean '" + *suggestion + "'?)";
        else message += " (expected one of: " + joinList(mAllowed) + ")";
        mDiagnostics.error(key.pos(), message);
    }
}

namespace {
std::string found(const Node& node) {
    return node.isScalar() ? "'" + node.text() + "'" : std::string(Node::kindName(node.kind()));
}
}  // namespace

std::optional<double> readNumber(const Node& node, Diagnostics& d) {
    if (node.isScalar() && !node.quoted()) {
        const std::string& t = node.text();
        double value = 0.0;
        const char* begin = t.data() + (!t.empty() && t[0] == '+' ? 1 : 0);
        const auto [end, error] = std::from_chars(begin, t.data() + t.size(), value);
        if (error == std::errc() && end == t.data() + t.size() && std::isfinite(value)) return value;
    }
    d.error(node.pos(), "expected a finite number, found " + found(node));
    return std::nullopt;
}

std::optional<int> readInt(const Node& node, Diagnostics& d) {
    if (node.isScalar() && !node.quoted()) {
        const std::string& t = node.text();
        int value = 0;
        const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
        if (error == std::errc() && end == t.data() + t.size()) return value;
    }
    d.error(node.pos(), "expected an integer, found " + found(node));
    return std::nullopt;
}

std::optional<bool> readBool(const Node& node, Diagnostics& d) {
    if (node.isScalar() && !node.quoted()) {
        if (node.text() == "true" || node.text() == "yes" || node.text() == "on") return true;
        if (node.text() == "false" || node.text() == "no" || node.text() == "off") return false;
    }
    d.error(node.pos(), "expected true or false, found " + found(node));
    return std::nullopt;
}

std::optional<std::string> readString(const Node& node, Diagnostics& d) {
    if (node.isScalar()) return node.text();
    d.error(node.pos(), "expected a text value, found " + found(node));
    return std::nullopt;
}

namespace {
// Checked as the type that is used: 1e39 is a finite double but infinity as a float.
std::optional<float> readFloat32(const Node& node, Diagnostics& d) {
    const auto v = readNumber(node, d);
    if (!v) return std::nullopt;
    if (std::abs(*v) > static_cast<double>(std::numeric_limits<float>::max())) {
        d.error(node.pos(), "number " + node.text() + " is outside the range of a 32-bit float (about 3.4e38)");
        return std::nullopt;
    }
    return static_cast<float>(*v);
}
}  // namespace

std::optional<std::vector<float>> readFloats(const Node& node, std::size_t count, Diagnostics& d) {
    std::vector<float> out;
    if (count == 1 && node.isScalar()) {
        const auto v = readFloat32(node, d);
        if (!v) return std::nullopt;
        return std::vector<float>{*v};
    }
    if (!node.isSequence() || node.size() != count) {
        d.error(node.pos(), "expected a list of " + std::to_string(count) + " numbers, found " +
                                (node.isSequence() ? "a list of " + std::to_string(node.size()) : found(node)));
        return std::nullopt;
    }
    bool ok = true;
    for (const Node& item : node.items()) {
        const auto v = readFloat32(item, d);
        ok = ok && v.has_value();
        out.push_back(v ? *v : 0.0f);
    }
    if (!ok) return std::nullopt;
    return out;
}

std::optional<std::size_t> readEnum(const Node& node, const std::string& what, const std::vector<std::string>& names, Diagnostics& d) {
    if (node.isScalar()) {
        for (std::size_t i = 0; i < names.size(); ++i)
            if (names[i] == node.text()) return i;
        std::string message = "unknown " + what + " '" + node.text() + "' (expected: " + joinList(names) + ")";
        d.error(node.pos(), message);
        return std::nullopt;
    }
    d.error(node.pos(), "expected a " + what + " (" + joinList(names) + "), found " + found(node));
    return std::nullopt;
}

void readSchemaVersion(const Node* node, const Node& root, const std::string& kind, int supported, Diagnostics& d) {
    if (!node) {
        d.error(root.pos(), "missing 'schema: " + kind + "/" + std::to_string(supported) + "' (every file names its schema version)");
        return;
    }
    const std::string expected = kind + "/";
    if (!node->isScalar() || !startsWith(node->text(), expected)) {
        d.error(node->pos(), "expected 'schema: " + kind + "/" + std::to_string(supported) + "', found '" + node->text() + "'");
        return;
    }
    int version = 0;
    const std::string number = node->text().substr(expected.size());
    const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), version);
    if (error != std::errc() || end != number.data() + number.size() || version < 1 || version > supported)
        d.error(node->pos(), "unsupported schema version '" + node->text() + "' (this build reads " + kind + "/1 to " + kind + "/" +
                                 std::to_string(supported) + ")");
}

}  // namespace tessera::describe
