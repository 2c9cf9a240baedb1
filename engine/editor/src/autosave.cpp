#include "tessera/editor/autosave.hpp"

#include <cstdlib>
#include <functional>
#include <system_error>

#include "tessera/core/text.hpp"

namespace tessera::editor {

namespace fs = std::filesystem;

Autosave::Autosave(fs::path folder) : mFolder(std::move(folder)) {
    if (!mFolder.empty()) return;
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) mFolder = fs::path(xdg) / "tessera" / "autosave";
    else if (const char* home = std::getenv("HOME"); home && *home) mFolder = fs::path(home) / ".config" / "tessera" / "autosave";
}

fs::path Autosave::sideFile(const std::string& scenePath) const {
    std::error_code ec;
    fs::path absolute = fs::absolute(scenePath, ec).lexically_normal();
    // The name says which scene it is; the hash keeps two scenes of one name in different folders apart.
    const std::size_t hash = std::hash<std::string>{}(absolute.string());
    char tag[17];
    std::snprintf(tag, sizeof tag, "%016zx", hash);
    return mFolder / (absolute.filename().string() + "." + tag + ".autosave");
}

bool Autosave::write(const std::string& scenePath, const std::string& text) const {
    if (!enabled()) return false;
    std::error_code ec;
    fs::create_directories(mFolder, ec);
    return !ec && writeFileAtomically(sideFile(scenePath).string(), text);
}

std::optional<fs::path> Autosave::pending(const std::string& scenePath) const {
    if (!enabled()) return std::nullopt;
    const fs::path side = sideFile(scenePath);
    std::error_code ec;
    if (!fs::is_regular_file(side, ec)) return std::nullopt;
    const auto sideTime = fs::last_write_time(side, ec);
    if (ec) return std::nullopt;
    const auto sceneTime = fs::last_write_time(scenePath, ec);
    if (!ec && sceneTime >= sideTime) return std::nullopt;  // the scene was saved after it: nothing to restore
    return side;
}

bool Autosave::restore(const std::string& scenePath) const {
    const fs::path side = sideFile(scenePath);
    const auto text = readTextFile(side.string());
    if (!text) return false;
    if (const auto before = readTextFile(scenePath)) (void)writeFileAtomically(side.string() + ".before-restore", *before);
    if (!writeFileAtomically(scenePath, *text)) return false;
    discard(scenePath);
    return true;
}

void Autosave::discard(const std::string& scenePath) const {
    std::error_code ec;
    fs::remove(sideFile(scenePath), ec);
}

}  // namespace tessera::editor
