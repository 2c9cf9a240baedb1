#pragma once
// Unsaved scene edits written to a side file every few seconds, so a crash loses nothing. The side file lives
// in the user's config folder ($XDG_CONFIG_HOME/tessera/autosave, else ~/.config/tessera/autosave), named
// after the scene file's absolute path, never next to the data (a file there would wake the hot reload).
// It holds the scene file as saving would write it; restoring writes it over the scene file (the file's
// previous text kept as `<side file>.before-restore`), and the hot reload loads it like any save.
#include <filesystem>
#include <optional>
#include <string>

namespace tessera::editor {

class Autosave {
public:
    // `folder` empty: the user's config folder as above (no home: autosave is off).
    explicit Autosave(std::filesystem::path folder = {});
    [[nodiscard]] bool enabled() const { return !mFolder.empty(); }

    // The side file of a scene file (by its absolute, normal path).
    [[nodiscard]] std::filesystem::path sideFile(const std::string& scenePath) const;
    [[nodiscard]] bool write(const std::string& scenePath, const std::string& text) const;
    // A side file newer than the scene file (left by a session that did not save); nullopt when none.
    [[nodiscard]] std::optional<std::filesystem::path> pending(const std::string& scenePath) const;
    // Writes the side file over the scene file (the scene's text first kept beside the side file) and removes it.
    [[nodiscard]] bool restore(const std::string& scenePath) const;
    void discard(const std::string& scenePath) const;

private:
    std::filesystem::path mFolder;
};

}  // namespace tessera::editor
