#include "options.hpp"

#include <cstdio>
#include <cstdlib>

namespace tessera::game {

namespace {
void usage() {
    std::fprintf(stderr,
                 "usage: tessera [SCENE | MODEL] [--size WxH] [--no-vsync] [--no-panels] [--no-watch] [--root DIR] [--allow-root DIR]...\n"
                 "               [--material FILE] [--select OBJECT] [--ui-scale S] [--quality high|medium|low|auto] [--camera N]\n"
                 "               [--screenshot FILE.png [--frames N]]\n"
                 "  SCENE defaults to data/scenes/temple.scene.yaml. A MODEL (.gltf, .glb, .obj, ...) is viewed under the\n"
                 "  default sky and sun with its first camera (--camera N: its camera N) or one framing it. In the window: right mouse to look, WASD to move,\n"
                 "  Q/E down/up, Shift faster, scroll to change speed, F1 panels, F5 reload everything, F12 screenshot of the view (screenshots/; Shift+F12 with the panels),\n"
                 "  Ctrl+Z / Ctrl+Shift+Z undo / redo, Ctrl+S save the scene, Esc quit (asks first with unsaved edits).\n"
                 "  --select OBJECT selects that scene object in the outliner at start; --ui-scale S sizes the panels (default: the\n"
                 "  monitor's content scale). Drop .gltf/.glb/.obj files onto the window to add them, an image on a texture slot.\n"
                 "  --quality picks the pipeline's quality preset (auto, the default: low on a software renderer such as llvmpipe).\n");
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
        else if (a == "--allow-root" && hasValue) o.allowedRoots.push_back(argv[++i]);
        else if (a == "--screenshot" && hasValue) o.screenshot = argv[++i];
        else if (a == "--material" && hasValue) o.material = argv[++i];
        else if (a == "--select" && hasValue) o.select = argv[++i];
        else if (a == "--quality" && hasValue) o.quality = argv[++i];
        else if (a == "--ui-scale" && hasValue) {
            o.uiScale = std::strtof(argv[++i], nullptr);
            if (!(o.uiScale >= 0.5f && o.uiScale <= 4.0f)) {
                std::fprintf(stderr, "tessera: --ui-scale must be between 0.5 and 4\n");
                exitCode = 2;
                return std::nullopt;
            }
        }
        else if (a == "--frames" && hasValue) o.frames = std::max(1, std::atoi(argv[++i]));
        else if (a == "--camera" && hasValue) {
            char* end = nullptr;
            const long n = std::strtol(argv[++i], &end, 10);
            if (!end || *end != '\0' || n < 0 || n > 100000) {
                std::fprintf(stderr, "tessera: --camera wants a camera index (0, 1, ...)\n");
                return std::nullopt;
            }
            o.camera = static_cast<int>(n);
        }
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
