// tessera_gen_assets: writes the procedural demo textures and models (see data/textures/README.md).
#include <cstdio>
#include <cstring>
#include <string>

#include "tessera/gen_assets/generate.hpp"

namespace {

void printUsage(std::FILE* to) {
    std::fprintf(to,
                 "usage: tessera_gen_assets [--out FOLDER]\n"
                 "Writes FOLDER/textures/*.png and FOLDER/models/pastry.* (FOLDER defaults to 'data').\n");
}

}  // namespace

int main(int argc, char** argv) {
    std::string out = "data";
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
            out = argv[++i];
        } else if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
            printUsage(stdout);
            return 0;
        } else {
            std::fprintf(stderr, "tessera_gen_assets: unknown argument '%s'\n", argv[i]);
            printUsage(stderr);
            return 2;
        }
    }
    const auto files = tessera::gen_assets::generateAll();
    if (const auto error = tessera::gen_assets::writeAll(files, out)) {
        std::fprintf(stderr, "tessera_gen_assets: error: %s\n", error->c_str());
        return 1;
    }
    std::size_t total = 0;
    for (const auto& file : files) {
        std::printf("%8zu  %s/%s\n", file.bytes.size(), out.c_str(), file.path.c_str());
        total += file.bytes.size();
    }
    std::printf("%8zu  total, %zu files\n", total, files.size());
    return 0;
}
