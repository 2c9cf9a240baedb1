#pragma once
// Where relative paths in data files are resolved: every path in a descriptor is relative to the project root
// (the folder holding data/ and shaders/), so files can move between folders without rewriting paths.
// A path a file names must lie inside the root or a folder allowed on purpose (`--allow-root DIR`, the folder of
// a file given on the command line): a descriptor cannot read /etc/passwd or ../../ of someone else's disk.
#include <optional>
#include <string>
#include <vector>

namespace tessera::asset {

class AssetRoots {
public:
    explicit AssetRoots(std::string root);
    // Finds the root: $TESSERA_ROOT, else the first folder at or above `start` that holds data/ and shaders/.
    [[nodiscard]] static std::optional<AssetRoots> discover(const std::string& start);

    [[nodiscard]] const std::string& root() const { return mRoot; }
    // Absolute paths pass through; relative ones are joined to the root.
    [[nodiscard]] std::string resolve(const std::string& path) const;
    // The inverse, for messages: a path below the root printed relative to it.
    [[nodiscard]] std::string display(const std::string& path) const;

    // Another folder whose files the data may name. Idempotent; a folder inside one already allowed adds nothing.
    void allow(const std::string& folder);
    // The folder of a file named on purpose (a scene or model given on the command line), when it is outside.
    void allowFolderOf(const std::string& file);
    [[nodiscard]] const std::vector<std::string>& allowed() const { return mAllowed; }
    // Whether `path` (resolved as resolve() does, then lexically normalised) lies inside the root or an allowed
    // folder, both as written and with its symbolic links resolved: a link inside the root that leads outside every
    // root is outside (allow its target with --allow-root to follow it).
    [[nodiscard]] bool contains(const std::string& path) const;
    // Whether `path` lies in `folder` or below it, after making both absolute and normal, both as written and with
    // their symbolic links resolved.
    [[nodiscard]] static bool inside(const std::string& path, const std::string& folder);
    // The message for a path that is not inside: what was searched and how to allow more.
    [[nodiscard]] std::string outside(const std::string& path) const;

private:
    std::string mRoot;
    std::vector<std::string> mAllowed;
};

}  // namespace tessera::asset
