// libFuzzer target: the GLSL preprocessor (#include resolution, #line mapping, limits, the loop check) on a
// stage file written into a scratch project; the input's '\x01' splits it into the stage and an include file.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "tessera/effect/glsl_preprocessor.hpp"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const fs::path root = [] {
        const fs::path r = fs::temp_directory_path() / ("tessera_fuzz_glsl_" + std::to_string(::getpid()));
        fs::create_directories(r / "data");
        fs::create_directories(r / "shaders" / "include" / "tessera");
        return r;
    }();
    const std::string input(reinterpret_cast<const char*>(data), size);
    const std::size_t split = input.find('\x01');
    std::ofstream(root / "shaders" / "stage.frag", std::ios::binary) << input.substr(0, split);
    std::ofstream(root / "shaders" / "include" / "tessera" / "extra.glsl", std::ios::binary)
        << (split == std::string::npos ? std::string() : input.substr(split + 1));
    tessera::describe::StageRef stage;
    stage.path = "shaders/stage.frag";
    const tessera::asset::AssetRoots roots(root.string());
    (void)tessera::effect::preprocessShader(stage, tessera::describe::Stage::Fragment, {}, roots);
    return 0;
}
