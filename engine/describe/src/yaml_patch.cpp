#include "tessera/describe/yaml_patch.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <optional>

namespace tessera::describe {

namespace {

struct Line {
    std::string body;
    std::string ending;  // "\n", "\r\n" or "" for a last line without one
};

std::vector<Line> splitKeepingEndings(std::string_view text) {
    std::vector<Line> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) {
            lines.push_back({std::string(text.substr(start)), ""});
            break;
        }
        const bool crlf = end > start && text[end - 1] == '\r';
        lines.push_back({std::string(text.substr(start, end - start - (crlf ? 1 : 0))), crlf ? "\r\n" : "\n"});
        start = end + 1;
    }
    return lines;
}

std::size_t indentOf(const std::string& body) {
    const std::size_t first = body.find_first_not_of(' ');
    return first == std::string::npos ? body.size() : first;
}

bool isContent(const std::string& body) {
    const std::size_t first = body.find_first_not_of(" \t");
    return first != std::string::npos && body[first] != '#';
}

// [begin, end) of a value starting at `from`: up to a comment ('#' after whitespace, outside quotes),
// without the whitespace before it.
std::pair<std::size_t, std::size_t> valueRange(const std::string& body, std::size_t from) {
    std::size_t begin = body.find_first_not_of(' ', from);
    if (begin == std::string::npos) return {body.size(), body.size()};
    char quote = 0;
    std::size_t end = body.size();
    for (std::size_t i = begin; i < body.size(); ++i) {
        const char c = body[i];
        if (quote) {
            if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
            quote = c;
        } else if (c == '#' && (i == begin || body[i - 1] == ' ' || body[i - 1] == '\t')) {
            end = i;
            break;
        }
    }
    while (end > begin && (body[end - 1] == ' ' || body[end - 1] == '\t')) --end;
    if (end == begin) return {begin, begin};
    return {begin, end};
}

struct KeyLine {
    std::string key;
    std::size_t colon = 0;       // index of the ':' after the key
    std::size_t valueBegin = 0;  // value range (empty when the value is on the following lines)
    std::size_t valueEnd = 0;
};

std::optional<KeyLine> parseKeyLine(const std::string& body, std::size_t indent) {
    if (indent >= body.size() || body[indent] == '-' || body[indent] == '#') return std::nullopt;
    KeyLine k;
    std::size_t i = indent;
    if (body[i] == '"' || body[i] == '\'') {
        const std::size_t close = body.find(body[i], i + 1);
        if (close == std::string::npos) return std::nullopt;
        k.key = body.substr(i + 1, close - i - 1);
        i = close + 1;
        if (i >= body.size() || body[i] != ':') return std::nullopt;
    } else {
        while (i < body.size() && !(body[i] == ':' && (i + 1 == body.size() || body[i + 1] == ' '))) ++i;
        if (i >= body.size()) return std::nullopt;
        k.key = body.substr(indent, i - indent);
    }
    k.colon = i;
    std::tie(k.valueBegin, k.valueEnd) = valueRange(body, i + 1);
    return k;
}

bool isItemLine(const std::string& body, std::size_t indent) {
    return indent < body.size() && body[indent] == '-' && (indent + 1 == body.size() || body[indent + 1] == ' ');
}

// Writes `value` as the inline value of a key line, keeping the spacing after ':' and any trailing comment.
std::string withInlineValue(const std::string& body, const KeyLine& k, const std::string& value) {
    if (k.valueBegin == k.valueEnd) {
        const std::string rest = body.substr(k.colon + 1);  // a trailing comment, with its spacing
        return body.substr(0, k.colon + 1) + " " + value + rest;
    }
    return body.substr(0, k.valueBegin) + value + body.substr(k.valueEnd);
}

struct Entry {
    std::size_t line = 0;  // the key line
    std::size_t end = 0;   // one past its last continuation line
    KeyLine key;
};

// The rewritten file is assembled from the original lines plus these per-line changes.
struct Plan {
    std::map<std::size_t, std::string> replace;
    std::map<std::size_t, bool> remove;
    std::map<std::size_t, std::vector<std::string>> insertAfter;  // an entry's new sequence items
    // New keys at the end of the section: after any items added to the last entry on the same line.
    std::map<std::size_t, std::vector<std::string>> appendAfter;
};

void rewriteEntry(const std::vector<Line>& lines, const Entry& e, const YamlValue& value, std::size_t childIndent, Plan& plan) {
    std::vector<std::size_t> content;
    for (std::size_t i = e.line + 1; i < e.end; ++i)
        if (isContent(lines[i].body)) content.push_back(i);
    const bool inlineBefore = e.key.valueBegin != e.key.valueEnd;
    if (value.elements.empty() || inlineBefore) {
        plan.replace[e.line] = withInlineValue(lines[e.line].body, e.key, value.text);
        for (std::size_t i : content) plan.remove[i] = true;
        return;
    }
    const std::size_t itemIndent = content.empty() ? childIndent + 2 : indentOf(lines[content.front()].body);
    bool simpleItems = !content.empty();
    for (std::size_t i : content) simpleItems = simpleItems && indentOf(lines[i].body) == itemIndent && isItemLine(lines[i].body, itemIndent);
    if (!simpleItems) {
        // Nested or empty block: write the elements afresh below the key.
        for (std::size_t i : content) plan.remove[i] = true;
        auto& added = plan.insertAfter[e.line];
        for (const std::string& element : value.elements) added.push_back(std::string(itemIndent, ' ') + "- " + element);
        return;
    }
    for (std::size_t n = 0; n < content.size(); ++n) {
        const std::string& body = lines[content[n]].body;
        if (n >= value.elements.size()) {
            plan.remove[content[n]] = true;
            continue;
        }
        const auto [begin, end] = valueRange(body, itemIndent + 1);
        if (begin == end) plan.replace[content[n]] = body.substr(0, itemIndent + 1) + " " + value.elements[n] + body.substr(itemIndent + 1);
        else plan.replace[content[n]] = body.substr(0, begin) + value.elements[n] + body.substr(end);
    }
    auto& added = plan.insertAfter[content.back()];
    for (std::size_t n = content.size(); n < value.elements.size(); ++n)
        added.push_back(std::string(itemIndent, ' ') + "- " + value.elements[n]);
}

std::vector<std::string> newEntryLines(const YamlEdit& edit, std::size_t childIndent) {
    const std::string indent(childIndent, ' ');
    if (edit.value.elements.empty()) return {indent + edit.key + ": " + edit.value.text};
    std::vector<std::string> out{indent + edit.key + ":"};
    for (const std::string& element : edit.value.elements) out.push_back(indent + "  - " + element);
    return out;
}

std::string assemble(const std::vector<Line>& lines, const Plan& plan, const std::string& newline) {
    std::string out;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        std::vector<std::string> added;
        for (const auto* from : {&plan.insertAfter, &plan.appendAfter})
            if (const auto it = from->find(i); it != from->end()) added.insert(added.end(), it->second.begin(), it->second.end());
        const bool last = i + 1 == lines.size();
        if (!plan.remove.count(i)) {
            const auto r = plan.replace.find(i);
            out += r != plan.replace.end() ? r->second : lines[i].body;
            // A last line without a newline keeps that property after lines are added below it.
            out += lines[i].ending.empty() && !added.empty() ? newline : lines[i].ending;
        }
        for (std::size_t n = 0; n < added.size(); ++n) {
            out += added[n];
            if (!(last && lines[i].ending.empty() && n + 1 == added.size())) out += newline;
        }
    }
    return out;
}

struct SectionLayout {
    std::vector<Entry> entries;
    std::size_t childIndent = 2;
    std::size_t lastContent = 0;  // appended keys go after this line
};

// The entries of the block mapping that starts at line `s`. An empty flow mapping (`parameters: {}`) is turned
// into a block through `plan`; anything else inline is refused.
Result<SectionLayout> readSection(const std::vector<Line>& lines, std::size_t s, std::string_view section, const std::string& displayPath,
                                  Plan& plan) {
    const KeyLine head = *parseKeyLine(lines[s].body, 0);
    if (head.valueBegin != head.valueEnd) {
        if (lines[s].body.substr(head.valueBegin, head.valueEnd - head.valueBegin) != "{}")
            return Result<SectionLayout>::failure({displayPath, static_cast<int>(s) + 1, static_cast<int>(head.valueBegin) + 1},
                                                  "'" + std::string(section) + "' is a flow mapping; only block mappings (one key per line) are edited");
        plan.replace[s] = lines[s].body.substr(0, head.colon + 1) + lines[s].body.substr(head.valueEnd);
    }
    std::size_t end = s + 1;
    while (end < lines.size() && !(isContent(lines[end].body) && indentOf(lines[end].body) == 0)) ++end;
    SectionLayout layout;
    layout.lastContent = s;
    std::optional<std::size_t> childIndent;
    for (std::size_t i = s + 1; i < end; ++i) {
        if (!isContent(lines[i].body)) continue;
        layout.lastContent = i;
        const std::size_t indent = indentOf(lines[i].body);
        if (!childIndent) childIndent = indent;
        if (indent < *childIndent)
            return Result<SectionLayout>::failure({displayPath, static_cast<int>(i) + 1, static_cast<int>(indent) + 1},
                                                  "line is indented less than the first key of '" + std::string(section) + "'");
        if (indent != *childIndent || isItemLine(lines[i].body, indent)) continue;  // continuation of the entry above
        auto k = parseKeyLine(lines[i].body, indent);
        if (!k) continue;
        if (!layout.entries.empty()) layout.entries.back().end = i;
        layout.entries.push_back({i, end, *k});
    }
    // Lines after the last content line (blank, comments) may introduce the next section: they stay after.
    if (!layout.entries.empty()) layout.entries.back().end = layout.lastContent + 1;
    layout.childIndent = childIndent.value_or(2);
    return layout;
}

}  // namespace

Result<std::string> patchYamlSection(std::string_view text, std::string_view section, const std::vector<YamlEdit>& edits,
                                     const std::string& displayPath) {
    const std::vector<Line> lines = splitKeepingEndings(text);
    const std::string newline = !lines.empty() && lines.front().ending == "\r\n" ? "\r\n" : "\n";
    Diagnostics d;
    std::optional<std::size_t> sectionLine;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string& body = lines[i].body;
        const std::size_t first = body.find_first_not_of(" \t");
        if (first != std::string::npos && body[first] != '#' && body.substr(0, first).find('\t') != std::string::npos)
            d.error({displayPath, static_cast<int>(i) + 1, 1}, "tab in indentation (YAML indents with spaces)");
        if (!sectionLine && indentOf(body) == 0 && isContent(body))
            if (auto k = parseKeyLine(body, 0); k && k->key == section) sectionLine = i;
    }
    if (d.hasErrors()) return d;
    if (!sectionLine) {
        std::string out(text);
        if (!out.empty() && out.back() != '\n') out += newline;
        out += std::string(section) + ":" + newline;
        for (const YamlEdit& edit : edits)
            for (const std::string& l : newEntryLines(edit, 2)) out += l + newline;
        return out;
    }
    Plan plan;
    auto layout = readSection(lines, *sectionLine, section, displayPath, plan);
    if (!layout) return std::move(layout.diagnostics());
    for (const YamlEdit& edit : edits) {
        const Entry* found = nullptr;
        for (const Entry& e : layout->entries)
            if (e.key.key == edit.key) found = &e;
        if (found) rewriteEntry(lines, *found, edit.value, layout->childIndent, plan);
        else
            for (const std::string& l : newEntryLines(edit, layout->childIndent)) plan.appendAfter[layout->lastContent].push_back(l);
    }
    return assemble(lines, plan, newline);
}

std::string formatYamlNumber(float value) {
    if (std::isnan(value)) return ".nan";
    if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
    char buffer[32];
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
    if (error != std::errc()) return "0";
    return std::string(buffer, end);
}

YamlValue formatParameterValue(const ParameterDesc& parameter, const std::vector<float>& values) {
    const std::size_t components = paramComponents(parameter.type);
    auto scalar = [&](float v) {
        switch (parameter.type) {
            case ParamType::Bool: return std::string(v != 0.0f ? "true" : "false");
            case ParamType::Int: return std::to_string(static_cast<long long>(std::lround(v)));
            default: return formatYamlNumber(v);
        }
    };
    auto element = [&](std::size_t first) {
        if (components == 1) return scalar(values[first]);
        std::string out = "[";
        for (std::size_t c = 0; c < components; ++c) out += (c ? ", " : "") + scalar(values[first + c]);
        return out + "]";
    };
    YamlValue out;
    if (components == 0 || values.size() < components) return out;
    if (parameter.arraySize <= 0) {
        out.text = element(0);
        return out;
    }
    // Elements left out of the file read as zero; trailing zero elements are left out again, so saving an
    // 8-slot wave array that uses five writes five lines, as the artist wrote them.
    std::size_t used = values.size() / components;
    auto zero = [&](std::size_t n) {
        for (std::size_t c = 0; c < components; ++c)
            if (values[n * components + c] != 0.0f) return false;
        return true;
    };
    while (used > 1 && zero(used - 1)) --used;
    for (std::size_t n = 0; n < used; ++n) out.elements.push_back(element(n * components));
    out.text = "[";
    for (std::size_t n = 0; n < out.elements.size(); ++n) out.text += (n ? ", " : "") + out.elements[n];
    out.text += "]";
    return out;
}

}  // namespace tessera::describe
