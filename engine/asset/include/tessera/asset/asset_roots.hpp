#pragma once
// Where relative paths in data files are resolved: every path in a descriptor is relative to the project root
// (the folder holding data/ and shaders/), so files can move between folders without rewriting paths.
#include <optional>
#include <string>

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

private:
    std::string mRoot;
};

}  // namespace tessera::asset
