#include "tessera/describe/yaml_edit.hpp"

#include <algorithm>
#include <charconv>
#include <functional>

namespace tessera::describe {

namespace {

std::string pathText(const std::vector<YamlPathStep>& steps, std::size_t count) {
    std::string out;
    for (std::size_t i = 0; i < count && i < steps.size(); ++i) {
        if (steps[i].index >= 0) out += "[" + std::to_string(steps[i].index) + "]";
        else out += (out.empty() ? "" : ".") + steps[i].key;
    }
    return out;
}

// Where a path leads: the node, or the mapping that lacks step `missing`.
struct Walk {
    const Node* node = nullptr;    // the node at the whole path (null when something is missing)
    const Node* parent = nullptr;  // the last collection reached
    std::size_t missing = 0;       // first step not found (== steps.size() when found)
    bool inFlow = false;           // the node (or the missing key) lies inside a flow collection
    std::string problem;           // set when the path cannot be followed at all (a key into a sequence, ...)
};

}  // namespace

Result<std::vector<YamlPathStep>> parseYamlPath(std::string_view path) {
    std::vector<YamlPathStep> steps;
    std::size_t i = 0;
    auto fail = [&](const std::string& why) {
        Diagnostics d;
        d.error({}, "path '" + std::string(path) + "': " + why);
        return Result<std::vector<YamlPathStep>>(std::move(d));
    };
    while (i < path.size()) {
        if (path[i] == '[') {
            const std::size_t close = path.find(']', i);
            if (close == std::string_view::npos) return fail("'[' without ']'");
            int index = -1;
            const auto [end, ec] = std::from_chars(path.data() + i + 1, path.data() + close, index);
            if (ec != std::errc() || end != path.data() + close || index < 0) return fail("an item index must be a number >= 0");
            steps.push_back({{}, index});
            i = close + 1;
            if (i < path.size() && path[i] == '.') ++i;
            continue;
        }
        const std::size_t stop = path.find_first_of(".[", i);
        const std::size_t end = stop == std::string_view::npos ? path.size() : stop;
        if (end == i) return fail("an empty key");
        steps.push_back({std::string(path.substr(i, end - i)), -1});
        i = end;
        if (i < path.size() && path[i] == '.') {
            ++i;
            if (i == path.size()) return fail("ends with '.'");
        }
    }
    if (steps.empty()) return fail("is empty");
    return steps;
}

Result<YamlEditor> YamlEditor::open(const std::string& displayPath, std::string text) {
    auto root = parseDocument(displayPath, text);
    if (!root) return root.diagnostics();
    YamlEditor editor;
    editor.mDisplayPath = displayPath;
    editor.mText = std::move(text);
    editor.mRoot = root.take();
    editor.mLineStarts.push_back(0);
    for (std::size_t i = 0; i < editor.mText.size(); ++i)
        if (editor.mText[i] == '\n') editor.mLineStarts.push_back(i + 1);
    return editor;
}

std::size_t YamlEditor::offsetOf(const SourcePos& pos) const {
    if (pos.line <= 0) return 0;
    const std::size_t line = std::min(static_cast<std::size_t>(pos.line - 1), mLineStarts.size() - 1);
    return std::min(mLineStarts[line] + static_cast<std::size_t>(std::max(pos.column - 1, 0)), mText.size());
}

std::size_t YamlEditor::lineEnd(std::size_t offset) const {
    const std::size_t end = mText.find('\n', offset);
    return end == std::string::npos ? mText.size() : end;
}

std::size_t YamlEditor::lineStart(std::size_t offset) const {
    const auto it = std::upper_bound(mLineStarts.begin(), mLineStarts.end(), offset);
    return it == mLineStarts.begin() ? 0 : *(it - 1);
}

bool YamlEditor::isFlow(const Node& collection) const {
    const std::size_t o = offsetOf(collection.pos());
    return o < mText.size() && (mText[o] == '[' || mText[o] == '{');
}

std::size_t YamlEditor::endOf(const Node& node, bool inFlow) const {
    const std::size_t o = offsetOf(node.pos());
    if (o >= mText.size()) return mText.size();
    const char c = mText[o];
    if ((node.isMap() || node.isSequence()) && (c == '[' || c == '{')) {
        int depth = 0;
        char quote = 0;
        for (std::size_t i = o; i < mText.size(); ++i) {
            const char ch = mText[i];
            if (quote) {
                if (quote == '"' && ch == '\\') ++i;
                else if (ch == quote) quote = 0;
            } else if (ch == '"' || ch == '\'') {
                quote = ch;
            } else if (ch == '#' && i > 0 && (mText[i - 1] == ' ' || mText[i - 1] == '\t' || mText[i - 1] == '\n')) {
                i = lineEnd(i);
            } else if (ch == '[' || ch == '{') {
                ++depth;
            } else if ((ch == ']' || ch == '}') && --depth == 0) {
                return i + 1;
            }
        }
        return mText.size();
    }
    if (node.isMap() || node.isSequence()) {  // block: as far as its last child reaches
        std::size_t end = o;
        for (const Node& key : node.keys()) end = std::max(end, endOf(key, false));
        for (const Node& item : node.items()) end = std::max(end, endOf(item, false));
        return end;
    }
    if (c == '"' || c == '\'') {
        for (std::size_t i = o + 1; i < mText.size(); ++i) {
            if (c == '"' && mText[i] == '\\') ++i;
            else if (mText[i] == c) {
                if (c == '\'' && i + 1 < mText.size() && mText[i + 1] == '\'') ++i;  // '' is a quote inside
                else return i + 1;
            }
        }
        return mText.size();
    }
    if ((c == '|' || c == '>') && !inFlow) {  // a block scalar: the lines indented more than its key's
        const std::size_t start = lineStart(o);
        const std::size_t keyIndent = mText.find_first_not_of(' ', start) - start;
        std::size_t end = lineEnd(o);
        for (std::size_t line = end + 1; line < mText.size(); line = lineEnd(line) + 1) {
            const std::size_t first = mText.find_first_not_of(' ', line);
            if (first == std::string::npos) break;
            if (mText[first] == '\n' || mText[first] == '\r') continue;  // blank lines belong to it
            if (first - line <= keyIndent) break;
            end = lineEnd(line);
        }
        return end;
    }
    std::size_t i = o;
    for (; i < mText.size(); ++i) {
        const char ch = mText[i];
        if (ch == '\n' || ch == '\r') break;
        if (ch == '#' && i > o && (mText[i - 1] == ' ' || mText[i - 1] == '\t')) break;
        if (inFlow && (ch == ',' || ch == ']' || ch == '}')) break;
    }
    while (i > o && (mText[i - 1] == ' ' || mText[i - 1] == '\t')) --i;
    return i;
}

Diagnostics YamlEditor::replace(std::size_t begin, std::size_t end, std::string_view with, std::string_view what) {
    std::string text = mText.substr(0, begin);
    text += with;
    text += mText.substr(end);
    Diagnostics d;
    auto edited = open(mDisplayPath, std::move(text));
    if (!edited) {
        d.error({mDisplayPath}, "the edit of " + std::string(what) + " would not parse; the file is left as it was:");
        d.append(edited.diagnostics());
        return d;
    }
    *this = edited.take();
    return d;
}

namespace {

Walk walk(const Node& root, const std::vector<YamlPathStep>& steps, const std::function<bool(const Node&)>& isFlow) {
    Walk w;
    const Node* cur = &root;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const YamlPathStep& s = steps[i];
        w.parent = cur;
        if (cur->isMap() || cur->isSequence()) w.inFlow = w.inFlow || isFlow(*cur);
        if (s.index >= 0) {
            if (!cur->isSequence()) {
                w.problem = "'" + pathText(steps, i) + "' is not a sequence";
                return w;
            }
            if (static_cast<std::size_t>(s.index) >= cur->size()) {
                w.problem = "'" + pathText(steps, i) + "' has " + std::to_string(cur->size()) + " items, no item " + std::to_string(s.index);
                return w;
            }
            cur = &cur->items()[static_cast<std::size_t>(s.index)];
            continue;
        }
        if (!cur->isMap()) {
            w.problem = "'" + (i == 0 ? std::string("the document") : pathText(steps, i)) + "' is not a mapping";
            return w;
        }
        const Node* next = cur->find(s.key);
        if (!next) {
            w.missing = i;
            return w;
        }
        cur = next;
    }
    w.node = cur;
    w.missing = steps.size();
    return w;
}

}  // namespace

const Node* YamlEditor::find(std::string_view path) const {
    auto steps = parseYamlPath(path);
    if (!steps) return nullptr;
    return walk(mRoot, *steps, [this](const Node& n) { return isFlow(n); }).node;
}

Diagnostics YamlEditor::set(std::string_view path, std::string_view inlineValue) {
    Diagnostics d;
    auto steps = parseYamlPath(path);
    if (!steps) return steps.diagnostics();
    const Walk w = walk(mRoot, *steps, [this](const Node& n) { return isFlow(n); });
    if (!w.problem.empty()) {
        d.error({mDisplayPath}, "cannot set '" + std::string(path) + "': " + w.problem);
        return d;
    }
    if (w.node) {
        const Node& n = *w.node;
        if ((n.isMap() || n.isSequence()) && !isFlow(n)) {
            d.error(n.pos(), "cannot set '" + std::string(path) + "' as one value: it is a block " + (n.isMap() ? "mapping" : "sequence") +
                                 "; set its entries one by one");
            return d;
        }
        if (n.isNull()) {
            const std::size_t o = offsetOf(n.pos());
            const std::string_view at = std::string_view(mText).substr(o, 4);
            if (!(at.starts_with("~") || at == "null")) {
                d.error(n.pos(), "cannot set '" + std::string(path) + "': it has no value in the file to replace");
                return d;
            }
        }
        return replace(offsetOf(n.pos()), endOf(n, w.inFlow), inlineValue, "'" + std::string(path) + "'");
    }
    // Insert the first missing key into its mapping, with any further missing keys as flow mappings inside.
    const std::vector<YamlPathStep>& s = *steps;
    std::string value(inlineValue);
    for (std::size_t j = s.size(); j-- > w.missing + 1;) {
        if (s[j].index >= 0) {
            d.error({mDisplayPath}, "cannot set '" + std::string(path) + "': '" + pathText(s, w.missing + 1) + "' does not exist");
            return d;
        }
        value = "{" + s[j].key + ": " + value + "}";
    }
    const Node& map = *w.parent;
    const std::string entry = s[w.missing].key + ": " + value;
    if (isFlow(map)) {
        if (map.size() == 0) {
            const std::size_t close = endOf(map, true) - 1;
            return replace(close, close, entry, "'" + std::string(path) + "'");
        }
        const std::size_t after = endOf(map.items().back(), true);
        return replace(after, after, ", " + entry, "'" + std::string(path) + "'");
    }
    if (map.size() == 0) {
        d.error(map.pos(), "cannot set '" + std::string(path) + "': its mapping is empty");
        return d;
    }
    const std::size_t indent = static_cast<std::size_t>(std::max(map.keys().front().pos().column - 1, 0));
    const std::size_t at = lineEnd(std::max(endOf(map, false), std::size_t{1}) - 1);
    return replace(at, at, "\n" + std::string(indent, ' ') + entry, "'" + std::string(path) + "'");
}

Diagnostics YamlEditor::appendItem(std::string_view path, const std::vector<std::pair<std::string, std::string>>& entries) {
    Diagnostics d;
    auto steps = parseYamlPath(path);
    if (!steps) return steps.diagnostics();
    Walk w = walk(mRoot, *steps, [this](const Node& n) { return isFlow(n); });
    if (w.problem.empty() && !w.node) {  // no sequence yet: an empty flow one to append to
        d = set(path, "[]");
        if (d.hasErrors()) return d;
        w = walk(mRoot, *steps, [this](const Node& n) { return isFlow(n); });
    }
    if (!w.problem.empty() || !w.node || !w.node->isSequence()) {
        d.error({mDisplayPath}, "cannot append to '" + std::string(path) + "': " + (w.problem.empty() ? "it is not a sequence" : w.problem));
        return d;
    }
    const Node& seq = *w.node;
    const std::string what = "a new item of '" + std::string(path) + "'";
    if (isFlow(seq)) {
        std::string item = "{";
        for (std::size_t i = 0; i < entries.size(); ++i) item += (i ? ", " : "") + entries[i].first + ": " + entries[i].second;
        item += "}";
        if (seq.size() == 0) {
            const std::size_t close = endOf(seq, true) - 1;
            return replace(close, close, item, what);
        }
        const std::size_t after = endOf(seq.items().back(), true);
        return replace(after, after, ", " + item, what);
    }
    const Node& first = seq.items().front();
    const std::size_t firstAt = offsetOf(first.pos());
    const std::size_t line = lineStart(firstAt);
    const std::size_t dash = mText.rfind('-', firstAt);
    if (dash == std::string::npos || dash < line) {
        d.error(first.pos(), "cannot append to '" + std::string(path) + "': its first item is not on a '- ' line");
        return d;
    }
    const std::size_t dashIndent = dash - line;
    const std::size_t keyIndent = first.isMap() && !isFlow(first) ? firstAt - line : dashIndent + 2;
    std::string text;
    for (std::size_t i = 0; i < entries.size(); ++i)
        text += "\n" + std::string(i == 0 ? dashIndent : keyIndent, ' ') + (i == 0 ? "- " : "") + entries[i].first + ": " + entries[i].second;
    const std::size_t at = lineEnd(std::max(endOf(seq, false), std::size_t{1}) - 1);
    return replace(at, at, text, what);
}

Diagnostics YamlEditor::removeItem(std::string_view path, std::size_t index) {
    Diagnostics d;
    auto steps = parseYamlPath(path);
    if (!steps) return steps.diagnostics();
    const Walk w = walk(mRoot, *steps, [this](const Node& n) { return isFlow(n); });
    if (!w.problem.empty() || !w.node || !w.node->isSequence() || index >= w.node->size()) {
        d.error({mDisplayPath}, "cannot remove item " + std::to_string(index) + " of '" + std::string(path) + "': " +
                                    (!w.problem.empty() ? w.problem : !w.node ? "it does not exist" : !w.node->isSequence() ? "it is not a sequence" : "there is no such item"));
        return d;
    }
    const Node& seq = *w.node;
    const Node& item = seq.items()[index];
    const std::string what = "removing item " + std::to_string(index) + " of '" + std::string(path) + "'";
    if (isFlow(seq)) {
        std::size_t begin = offsetOf(item.pos()), end = endOf(item, true);
        if (index + 1 < seq.size()) end = offsetOf(seq.items()[index + 1].pos());
        else if (index > 0) begin = endOf(seq.items()[index - 1], true);
        return replace(begin, end, "", what);
    }
    const std::size_t itemAt = offsetOf(item.pos());
    const std::size_t dash = mText.rfind('-', itemAt);
    const std::size_t line = lineStart(itemAt);
    if (dash == std::string::npos || dash < line || mText.find_first_not_of(' ', line) != dash) {
        d.error(item.pos(), "cannot remove item " + std::to_string(index) + " of '" + std::string(path) + "': it does not start its own '- ' line");
        return d;
    }
    const std::size_t end = lineEnd(std::max(endOf(item, false), std::size_t{1}) - 1);
    if (seq.size() == 1) return replace(dash, end, "[]", what);  // the key keeps a value: an empty sequence
    return replace(line, std::min(end + 1, mText.size()), "", what);
}

}  // namespace tessera::describe
