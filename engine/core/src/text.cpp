#include "tessera/core/text.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tessera {

std::optional<std::string> readTextFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

namespace {
std::string sizeText(std::uintmax_t bytes) {
    if (bytes >= (1u << 20)) return std::to_string(bytes >> 20) + " MiB";
    if (bytes >= (1u << 10)) return std::to_string(bytes >> 10) + " KiB";
    return std::to_string(bytes) + " bytes";
}
}  // namespace

bool pathExists(const std::string& path) noexcept {
    std::error_code error;
    return std::filesystem::exists(std::filesystem::path(path), error) && !error;
}

std::string notARegularFile(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    if (error || !fs::exists(status)) return "it does not exist";
    switch (status.type()) {
        case fs::file_type::regular: return {};
        case fs::file_type::directory: return "it is a directory, not a file";
        case fs::file_type::fifo: return "it is a FIFO, not a regular file";
        case fs::file_type::character:
        case fs::file_type::block: return "it is a device, not a regular file";
        default: return "it is not a regular file";
    }
}

std::optional<std::string> readRegularFile(const std::string& path, std::size_t maxBytes, std::string& why) {
    namespace fs = std::filesystem;
    why = notARegularFile(path);
    if (!why.empty()) return std::nullopt;
    std::error_code error;
    const std::uintmax_t size = fs::file_size(path, error);
    if (error) {
        why = "its size cannot be read";
        return std::nullopt;
    }
    if (size > maxBytes) {
        why = "it is " + sizeText(size) + ", over the " + sizeText(maxBytes) + " limit for this kind of file";
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        why = "permission denied or unreadable";
        return std::nullopt;
    }
    std::string text(static_cast<std::size_t>(size), '\0');
    in.read(text.data(), static_cast<std::streamsize>(size));
    text.resize(static_cast<std::size_t>(in.gcount()));  // a file that shrank meanwhile
    return text;
}

bool writeFileAtomically(const std::string& path, std::string_view contents) {
    const std::string temporary = path + ".tmp";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) return false;
        out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
        if (!out) return false;
    }
    return std::rename(temporary.c_str(), path.c_str()) == 0;
}

std::vector<std::string_view> splitLines(std::string_view text) {
    std::vector<std::string_view> lines;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        lines.push_back(line);
        if (end == text.size()) break;
        start = end + 1;
    }
    return lines;
}

std::string lineOf(std::string_view text, int line) {
    if (line < 1) return {};
    const auto lines = splitLines(text);
    if (static_cast<std::size_t>(line) > lines.size()) return {};
    return std::string(lines[static_cast<std::size_t>(line) - 1]);
}

std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> previous(b.size() + 1), current(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        current[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
        }
        std::swap(previous, current);
    }
    return previous[b.size()];
}

std::optional<std::string> nearest(std::string_view word, const std::vector<std::string>& candidates) {
    std::optional<std::string> best;
    std::size_t bestDistance = 0;
    for (const std::string& candidate : candidates) {
        const std::size_t d = editDistance(word, candidate);
        if (!best || d < bestDistance) {
            best = candidate;
            bestDistance = d;
        }
    }
    // A suggestion further than about a third of the word away is noise, not help.
    if (best && bestDistance <= std::max<std::size_t>(2, word.size() / 3)) return best;
    return std::nullopt;
}

std::string joinList(const std::vector<std::string>& items, std::string_view separator) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (i) out += separator;
        out += items[i];
    }
    return out;
}

bool endsWith(std::string_view text, std::string_view suffix) {
    return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

bool startsWith(std::string_view text, std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; }

}  // namespace tessera
