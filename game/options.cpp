#include "options.hpp"

#include <cstdio>
#include <cstdlib>

namespace tessera::game {

namespace {
void usage() {
    std::fprintf(stderr,
                 "usage: tessera [SCENE] [--size WxH] [--no-vsync] [--no-panels] [--no-watch] [--root DIR]\n"
                 "               [--material FILE] [--screenshot FILE.png [--frames N]]\n"
                 "  SCENE defaults to data/scenes/temple.scene.yaml. In the window: right mouse to look, WASD to move,\n"
                 "  Q/E down/up, Shift faster, scroll to change speed, F1 panels, F5 reload everything, Esc quit.\n");
}
}  // namespace

std::optional<GameOptions> parseOptions(int argc, char** argv, int& exitCode) {
    GameOptions o;
    exitCode = 2;
    bool sceneGiven = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool hasValue = i + 1 < argc;
        if (a == "--size" && hasValue) {
            if (std::sscanf(argv[++i], "%dx%d", &o.width, &o.height) != 2 || o.width < 64 || o.height < 64) {
                std::fprintf(stderr, "tessera: --size wants WxH, at least 64x64\n");
                return std::nullopt;
            }
        } else if (a == "--no-vsync") o.vsync = false;
        else if (a == "--no-panels") o.panels = false;
        else if (a == "--no-watch") o.watch = false;
        else if (a == "--root" && hasValue) o.root = argv[++i];
        else if (a == "--screenshot" && hasValue) o.screenshot = argv[++i];
        else if (a == "--material" && hasValue) o.material = argv[++i];
        else if (a == "--frames" && hasValue) o.frames = std::max(1, std::atoi(argv[++i]));
        else if (a == "--help" || a == "-h") {
            usage();
            exitCode = 0;
            return std::nullopt;
        } else if (!a.empty() && a[0] != '-' && !sceneGiven) {
            o.scene = a;
            sceneGiven = true;
        } else {
            std::fprintf(stderr, "tessera: unknown argument '%s'\n", a.c_str());
            usage();
            return std::nullopt;
        }
    }
    return o;
}

}  // namespace tessera::game
