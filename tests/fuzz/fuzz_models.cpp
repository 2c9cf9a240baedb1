// libFuzzer target: model import (the glTF and OBJ preflights, then Assimp on what they accept). The first
// byte picks the file name's extension (.gltf, .glb, .obj); the rest is the file.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "tessera/asset/model_import.hpp"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    static const fs::path folder = [] {
        const fs::path f = fs::temp_directory_path() / ("tessera_fuzz_models_" + std::to_string(::getpid()));
        fs::create_directories(f);
        return f;
    }();
    static const char* const kNames[] = {"m.gltf", "m.glb", "m.obj"};
    const fs::path path = folder / kNames[data[0] % 3];
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
    tessera::asset::ModelImportLimits limits;
    limits.maxVertices = 200'000;  // keeps each run short; the limit itself is what is exercised
    (void)tessera::asset::importModel(path.string(), limits);
    return 0;
}
