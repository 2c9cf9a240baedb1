#include "json_locate.hpp"

#include <cctype>
#include <cstdlib>

namespace tessera::asset::detail {

namespace {

struct Scanner {
    std::string_view text;
    std::size_t at = 0;

    void space() {
        while (at < text.size() && (text[at] == ' ' || text[at] == '\t' || text[at] == '\n' || text[at] == '\r')) ++at;
    }
    // A string from its opening quote; returns its raw content (escapes kept: keys glTF uses have none).
    std::string_view string() {
        const std::size_t start = ++at;
        while (at < text.size() && text[at] != '"') at += text[at] == '\\' ? 2 : 1;
        const std::string_view content = text.substr(start, std::min(at, text.size()) - start);
        ++at;
        return content;
    }
    // Past one value of any kind, without recursion (the preflight bounds nesting, but a scan should not care).
    void skipValue() {
        space();
        int depth = 0;
        while (at < text.size()) {
            const char c = text[at];
            if (c == '"') {
                string();
            } else if (c == '{' || c == '[') {
                ++depth;
                ++at;
            } else if (c == '}' || c == ']') {
                if (depth == 0) return;  // the end of the container holding this value
                --depth;
                ++at;
            } else if (c == ',' && depth == 0) {
                return;
            } else {
                ++at;
            }
            if (depth == 0 && (c == '"' || c == '}' || c == ']')) return;
        }
    }
};

}  // namespace

std::optional<std::size_t> jsonOffset(std::string_view text, const std::vector<std::string>& tokens) {
    Scanner s{text};
    s.space();
    std::size_t found = s.at;
    for (const std::string& token : tokens) {
        s.space();
        if (s.at >= text.size()) return std::nullopt;
        if (text[s.at] == '{') {
            ++s.at;
            bool matched = false;
            while (true) {
                s.space();
                if (s.at >= text.size() || text[s.at] != '"') return std::nullopt;
                const std::size_t keyAt = s.at;
                const std::string_view key = s.string();
                s.space();
                if (s.at >= text.size() || text[s.at] != ':') return std::nullopt;
                ++s.at;
                if (key == token) {
                    found = keyAt;
                    matched = true;
                    break;
                }
                s.skipValue();
                s.space();
                if (s.at >= text.size() || text[s.at] != ',') return std::nullopt;
                ++s.at;
            }
            if (!matched) return std::nullopt;
        } else if (text[s.at] == '[') {
            char* end = nullptr;
            const unsigned long index = std::strtoul(token.c_str(), &end, 10);
            if (token.empty() || *end != '\0') return std::nullopt;
            ++s.at;
            for (unsigned long i = 0; i < index; ++i) {
                s.skipValue();
                s.space();
                if (s.at >= text.size() || text[s.at] != ',') return std::nullopt;
                ++s.at;
            }
            s.space();
            if (s.at >= text.size() || text[s.at] == ']') return std::nullopt;
            found = s.at;
        } else {
            return std::nullopt;
        }
    }
    return found;
}

void lineAndColumn(std::string_view text, std::size_t offset, int& line, int& column) {
    offset = std::min(offset, text.size());
    line = 1;
    column = 1;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') ++line, column = 1;
        else ++column;
    }
}

std::vector<std::string> gltfSubject(std::string_view message) {
    struct Word {
        std::string_view word;
        const char* token;
    };
    // Longest first where one word begins another ("bufferView" before "buffer", "KHR_lights_punctual light").
    static const Word kWords[] = {{"KHR_lights_punctual light", "lights"}, {"morph target", "targets"}, {"bufferView", "bufferViews"},
                                  {"buffer", "buffers"},   {"accessor", "accessors"},   {"animation", "animations"},
                                  {"channel", "channels"}, {"sampler", "samplers"},     {"primitive", "primitives"},
                                  {"material", "materials"}, {"texture", "textures"},   {"camera", "cameras"},
                                  {"image", "images"},     {"scene", "scenes"},         {"skin", "skins"},
                                  {"mesh", "meshes"},      {"node", "nodes"}};
    std::vector<std::string> tokens;
    std::string_view rest = message;
    const auto number = [&](std::string_view& s) -> std::optional<std::string> {
        std::size_t n = 0;
        while (n < s.size() && std::isdigit(static_cast<unsigned char>(s[n]))) ++n;
        if (n == 0) return std::nullopt;
        std::string digits(s.substr(0, n));
        s.remove_prefix(n);
        return digits;
    };
    if (rest.rfind("glTF ", 0) == 0) {  // the preflight's "glTF mesh 0 primitive 1 ..."
        rest.remove_prefix(5);
        while (true) {
            bool matched = false;
            for (const Word& w : kWords) {
                if (rest.rfind(w.word, 0) != 0 || rest.size() <= w.word.size() + 1 || rest[w.word.size()] != ' ') continue;
                std::string_view after = rest.substr(w.word.size() + 1);
                const auto index = number(after);
                if (!index) continue;
                if (std::string_view(w.token) == "lights") tokens.insert(tokens.end(), {"extensions", "KHR_lights_punctual"});
                tokens.insert(tokens.end(), {w.token, *index});
                rest = after;
                if (!rest.empty() && rest[0] == ' ') rest.remove_prefix(1);
                matched = true;
                break;
            }
            if (!matched) break;
        }
        return tokens;
    }
    // The readers' "meshes[0].primitives[1]: ..." / "animations[0].samplers[2]: ...".
    while (!rest.empty()) {
        const std::size_t open = rest.find('[');
        if (open == std::string_view::npos || open == 0) break;
        const std::string_view key = rest.substr(0, open);
        if (key.find_first_of(" :") != std::string_view::npos) break;
        std::string_view after = rest.substr(open + 1);
        const auto index = number(after);
        if (!index || after.empty() || after[0] != ']') break;
        tokens.insert(tokens.end(), {std::string(key), *index});
        rest = after.substr(1);
        if (rest.empty() || rest[0] != '.') break;
        rest.remove_prefix(1);
    }
    return tokens;
}

SourcePos gltfMessagePosition(const std::string& file, std::string_view text, std::string_view message) {
    SourcePos pos{file};
    const std::vector<std::string> tokens = gltfSubject(message);
    if (tokens.empty()) return pos;
    // The deepest element the text has (a morph target's primitive when the target cannot be found, and so on).
    for (std::size_t n = tokens.size(); n >= 2; n -= 2) {
        const std::vector<std::string> prefix(tokens.begin(), tokens.begin() + static_cast<std::ptrdiff_t>(n));
        if (const auto offset = jsonOffset(text, prefix)) {
            lineAndColumn(text, *offset, pos.line, pos.column);
            return pos;
        }
    }
    return pos;
}

}  // namespace tessera::asset::detail
