// tessera_gen_assets: writes the procedural demo textures and models (see data/textures/README.md).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <fstream>

#include "tessera/gen_assets/generate.hpp"
#include "tessera/gen_assets/model_writers.hpp"

namespace {

void printUsage(std::FILE* to) {
    std::fprintf(to,
                 "usage: tessera_gen_assets [--out FOLDER]\n"
                 "       tessera_gen_assets --large-glb FILE.glb [--triangles N] [--materials M]\n"
                 "       tessera_gen_assets --skinned-character FILE.gltf [--vertices N] [--rigid]\n"
                 "Writes FOLDER/textures/*.png, FOLDER/models/*, FOLDER/environments/* (FOLDER defaults to 'data'); or one large\n"
                 "binary glTF of M spheres with their own materials and about N triangles (default 1000000, 200) for benchmarks;\n"
                 "or a figure of about N vertices (default 10000) skinned to 16 swaying bones (--rigid: the same without the skin).\n");
}

}  // namespace

int main(int argc, char** argv) {
    std::string out = "data", large, character;
    long triangles = 1000000, materials = 200, vertices = 10000;
    bool rigid = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
            out = argv[++i];
        } else if (std::strcmp(argv[i], "--large-glb") == 0 && i + 1 < argc) {
            large = argv[++i];
        } else if (std::strcmp(argv[i], "--skinned-character") == 0 && i + 1 < argc) {
            character = argv[++i];
        } else if (std::strcmp(argv[i], "--vertices") == 0 && i + 1 < argc) {
            vertices = std::strtol(argv[++i], nullptr, 10);
        } else if (std::strcmp(argv[i], "--rigid") == 0) {
            rigid = true;
        } else if (std::strcmp(argv[i], "--triangles") == 0 && i + 1 < argc) {
            triangles = std::strtol(argv[++i], nullptr, 10);
        } else if (std::strcmp(argv[i], "--materials") == 0 && i + 1 < argc) {
            materials = std::strtol(argv[++i], nullptr, 10);
        } else if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
            printUsage(stdout);
            return 0;
        } else {
            std::fprintf(stderr, "tessera_gen_assets: unknown argument '%s'\n", argv[i]);
            printUsage(stderr);
            return 2;
        }
    }
    if (!character.empty()) {
        if (vertices < 100 || vertices > 10000000) {
            std::fprintf(stderr, "tessera_gen_assets: --vertices wants 100..1e7\n");
            return 2;
        }
        const std::string text = tessera::gen_assets::writeSkinnedCharacterGltf(static_cast<int>(vertices), !rigid);
        std::ofstream file(character, std::ios::binary);
        file << text;
        if (!file) {
            std::fprintf(stderr, "tessera_gen_assets: error: cannot write %s\n", character.c_str());
            return 1;
        }
        std::printf("%8zu  %s\n", text.size(), character.c_str());
        return 0;
    }
    if (!large.empty()) {
        if (triangles < 8 || triangles > 100000000 || materials < 1 || materials > 100000) {
            std::fprintf(stderr, "tessera_gen_assets: --triangles wants 8..1e8 and --materials 1..100000\n");
            return 2;
        }
        const auto bytes = tessera::gen_assets::writeLargeGlb(static_cast<std::size_t>(triangles), static_cast<int>(materials));
        std::ofstream file(large, std::ios::binary);
        file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        if (!file) {
            std::fprintf(stderr, "tessera_gen_assets: error: cannot write %s\n", large.c_str());
            return 1;
        }
        std::printf("%8zu  %s\n", bytes.size(), large.c_str());
        return 0;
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
