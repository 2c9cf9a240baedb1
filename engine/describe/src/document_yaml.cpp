// YAML through yaml-cpp. Its marks are 0-based; ours are 1-based.
#include <yaml-cpp/yaml.h>

#include <set>

#include "tessera/describe/document.hpp"

namespace tessera::describe {

namespace {

SourcePos position(const std::string& path, const YAML::Mark& mark) {
    if (mark.line < 0) return {path};
    return {path, mark.line + 1, mark.column + 1};
}

Node convert(const std::string& path, const YAML::Node& node, Diagnostics& diagnostics) {
    const SourcePos pos = position(path, node.Mark());
    switch (node.Type()) {
        case YAML::NodeType::Undefined:
        case YAML::NodeType::Null: return Node::null(pos);
        case YAML::NodeType::Scalar: return Node::scalar(node.Scalar(), pos, node.Tag() == "!");
        case YAML::NodeType::Sequence: {
            Node out = Node::sequence(pos);
            for (const auto& item : node) out.push(convert(path, item, diagnostics));
            return out;
        }
        case YAML::NodeType::Map: {
            Node out = Node::map(pos);
            std::set<std::string> seen;
            for (const auto& entry : node) {
                Node key = convert(path, entry.first, diagnostics);
                if (!key.isScalar()) {
                    diagnostics.error(key.pos(), "mapping keys must be plain names");
                    continue;
                }
                if (!seen.insert(key.text()).second) {
                    diagnostics.error(key.pos(), "duplicate key '" + key.text() + "'");
                    continue;
                }
                out.insert(std::move(key), convert(path, entry.second, diagnostics));
            }
            return out;
        }
    }
    return Node::null(pos);
}

}  // namespace

Result<Node> parseYaml(const std::string& path, std::string_view text) {
    Diagnostics diagnostics;
    try {
        const YAML::Node root = YAML::Load(std::string(text));
        Node out = convert(path, root, diagnostics);
        if (diagnostics.hasErrors()) return diagnostics;
        return out;
    } catch (const YAML::Exception& e) {
        // e.msg is the message without yaml-cpp's own "line N, column M" prefix.
        diagnostics.error(position(path, e.mark), "YAML syntax error: " + e.msg);
        return diagnostics;
    }
}

}  // namespace tessera::describe
