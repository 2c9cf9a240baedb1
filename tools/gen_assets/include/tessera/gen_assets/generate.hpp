#pragma once
// Everything tessera_gen_assets writes, built in memory first so tests can check it without a disk.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tessera::gen_assets {

struct GeneratedFile {
    std::string path;         // relative to the output folder, e.g. "textures/brick_color.png"
    std::string description;  // what it is, for the folder's README.md
    std::vector<std::uint8_t> bytes;
};

// Every generated file in a fixed order, including textures/README.md and models/README.md.
[[nodiscard]] std::vector<GeneratedFile> generateAll();

// Writes the files below `outFolder`, creating sub-folders. Returns an error message on failure.
[[nodiscard]] std::optional<std::string> writeAll(const std::vector<GeneratedFile>& files, const std::string& outFolder);

}  // namespace tessera::gen_assets
