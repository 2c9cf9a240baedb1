#include "obj_preflight.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tessera::asset::detail {

namespace {

constexpr std::size_t kMaxErrors = 20;

struct Reference {
    std::string text;  // as written, since huge values are saturated in `index`
    std::int64_t index = 0;
    int line = 0;
    bool relative = false;
    std::int64_t countAtLine = 0;  // elements defined before this line (what a negative index counts back from)
};

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::string_view nextToken(std::string_view& rest) {
    std::size_t start = 0;
    while (start < rest.size() && isSpace(rest[start])) ++start;
    std::size_t end = start;
    while (end < rest.size() && !isSpace(rest[end])) ++end;
    const std::string_view token = rest.substr(start, end - start);
    rest.remove_prefix(end);
    return token;
}

// An OBJ index: optional sign and digits. Values too large for 64 bits saturate (they are out of range anyway).
std::optional<std::int64_t> parseIndex(std::string_view text) {
    bool negative = false;
    if (!text.empty() && (text[0] == '-' || text[0] == '+')) {
        negative = text[0] == '-';
        text.remove_prefix(1);
    }
    if (text.empty()) return std::nullopt;
    std::int64_t value = 0;
    for (char c : text) {
        if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
        value = value > (INT64_MAX - 9) / 10 ? INT64_MAX / 2 : value * 10 + (c - '0');
    }
    return negative ? -value : value;
}

}  // namespace

bool looksLikeObj(const std::string& path) {
    if (path.size() < 4) return false;
    std::string extension = path.substr(path.size() - 4);
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension == ".obj";
}

void preflightObj(const std::string& path, const std::string& contents, Diagnostics& out) {
    // Kinds: 0 vertex, 1 texture coordinate, 2 normal (the three slots of "v/vt/vn").
    static constexpr std::array<const char*, 3> kNames = {"vertex", "texture coordinate", "normal"};
    std::array<std::int64_t, 3> counts{};
    std::array<std::vector<Reference>, 3> references;
    std::size_t errors = 0;
    const auto error = [&](int line, const std::string& message) {
        if (++errors <= kMaxErrors) out.error(SourcePos{path, line, 0}, message);
    };

    std::string_view text = contents;
    int line = 0;
    while (!text.empty()) {
        ++line;
        const std::size_t end = std::min(text.find('\n'), text.size());
        std::string_view rest = text.substr(0, end);
        text.remove_prefix(std::min(end + 1, text.size()));
        if (const std::size_t comment = rest.find('#'); comment != std::string_view::npos) rest = rest.substr(0, comment);
        const std::string_view keyword = nextToken(rest);
        if (keyword == "v") ++counts[0];
        else if (keyword == "vt") ++counts[1];
        else if (keyword == "vn") ++counts[2];
        if (keyword != "f" && keyword != "l" && keyword != "p") continue;

        for (std::string_view corner = nextToken(rest); !corner.empty(); corner = nextToken(rest)) {
            std::size_t slot = 0;
            std::size_t start = 0;
            while (slot < 3) {
                const std::size_t slash = std::min(corner.find('/', start), corner.size());
                const std::string_view part = corner.substr(start, slash - start);
                if (!part.empty() || slot == 0) {
                    const std::optional<std::int64_t> index = parseIndex(part);
                    if (!index) {
                        error(line, "malformed " + std::string(kNames[slot]) + " index '" + std::string(part) + "' in '" +
                                        std::string(keyword) + "' element");
                    } else if (*index == 0) {
                        error(line, std::string(kNames[slot]) + " index 0 is not valid (OBJ counts from 1)");
                    } else {
                        references[slot].push_back({std::string(part), *index, line, *index < 0, counts[slot]});
                    }
                }
                if (slash >= corner.size()) break;
                start = slash + 1;
                ++slot;
            }
        }
    }
    // Positive indices may refer forward (Assimp resolves them after reading the whole file); negative ones
    // count back from the elements defined so far.
    for (std::size_t slot = 0; slot < 3; ++slot)
        for (const Reference& r : references[slot]) {
            const std::int64_t available = r.relative ? r.countAtLine : counts[slot];
            const std::int64_t magnitude = r.relative ? -r.index : r.index;
            if (magnitude > available)
                error(r.line, std::string(kNames[slot]) + " index " + r.text + " is out of range (" +
                                  (r.relative ? std::to_string(r.countAtLine) + " defined before this line" : "the file has " + std::to_string(counts[slot])) +
                                  ")");
        }
    if (errors > kMaxErrors) out.error(SourcePos{path}, "too many OBJ errors; stopped reporting");
}

}  // namespace tessera::asset::detail
