// tessera_render: renders a scene file, or a model file (.gltf, .glb, .obj, ...) under the default sky, headless to a PNG.
//   tessera_render FILE --out x.png --size WxH [--time T] [--camera N] [--backend auto|osmesa|egl] [--stats] [--root DIR] [--switch NAME=on|off]...
//                  [--quality high|medium|low|auto]   (a pipeline quality preset; auto, the default: low on a software renderer, as the
//                  game picks there - MSAA 4x costs llvmpipe 5-6x the opaque and water passes - high elsewhere; the goldens use high)
//                  [--werror]   (any warning - load, shader compile, render - fails the run and writes nothing)
//                  [--frames N] (frames drawn, the last written and timed; 2 by default; temporal AA converges over 64: --quality taa --frames 64)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "headless.hpp"
#include "tessera/core/text.hpp"
#include "tessera/core/clock.hpp"
#include "tessera/gl/loader.hpp"
#include "tessera/asset/image_data.hpp"
#include "tessera/render/renderer.hpp"

using namespace tessera;

namespace {
int usage() {
    std::fprintf(stderr,
                 "usage: tessera_render SCENE|MODEL --out FILE.png [--size WxH] [--time T] [--camera N] [--backend auto|osmesa|egl] [--stats] [--root DIR] [--allow-root DIR]... [--switch NAME=on|off]... [--quality high|medium|low|taa|auto] [--frames N] [--werror]\n"
                 "  MODEL (.gltf, .glb, .obj, ...): viewed under the default sky and sun with its first camera, its camera N, or one framing it\n");
    return 2;
}
double since(Clock::time_point t) { return millisecondsSince(t); }
}  // namespace

int main(int argc, char** argv) {
    std::string scene, out, root, backendName = "auto";
    int width = 640, height = 360;
    float time = 0.0f;
    int camera = -1;
    bool stats = false;
    bool werror = false;
    std::vector<std::pair<std::string, bool>> switches;  // pipeline switches, e.g. dof=off
    int frames = 2;  // the first (its programs' first draws) and the timed last
    std::string quality = "auto";                         // what the game takes on this device (high: the files as they are, the goldens' settings)
    std::vector<std::string> allowed;                    // --allow-root folders
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
        if (a == "--out") out = next();
        else if (a == "--size") {
            if (!tools::parseSize(next(), width, height)) return usage();
        } else if (a == "--time") time = std::strtof(next().c_str(), nullptr);
        else if (a == "--backend") backendName = next();
        else if (a == "--stats") stats = true;
        else if (a == "--werror") werror = true;
        else if (a == "--camera") {
            const std::string n = next();
            char* end = nullptr;
            const long v = std::strtol(n.c_str(), &end, 10);
            if (n.empty() || *end != '\0' || v < 0 || v > 100000) {
                std::fprintf(stderr, "tessera_render: --camera wants a camera index (0, 1, ...), got '%s'\n", n.c_str());
                return usage();
            }
            camera = static_cast<int>(v);
        }
        else if (a == "--root") root = next();
        else if (a == "--allow-root") allowed.push_back(next());
        else if (a == "--switch") {
            const std::string s = next();
            const std::size_t eq = s.find('=');
            if (eq == std::string::npos || (s.substr(eq + 1) != "on" && s.substr(eq + 1) != "off")) {
                std::fprintf(stderr, "tessera_render: --switch wants NAME=on or NAME=off, got '%s'\n", s.c_str());
                return usage();
            }
            switches.emplace_back(s.substr(0, eq), s.substr(eq + 1) == "on");
        }
        else if (a == "--quality") quality = next();
        else if (a == "--frames") frames = std::max(2, std::atoi(next().c_str()));
        else if (a == "--help" || a == "-h") return usage(), 0;
        else if (!a.empty() && a[0] != '-' && scene.empty()) scene = a;
        else {
            std::fprintf(stderr, "tessera_render: unknown argument '%s'\n", a.c_str());
            return usage();
        }
    }
    if (scene.empty() || out.empty()) return usage();
    const auto backend = platform::parseBackend(backendName);
    if (!backend || *backend == platform::Backend::Window) {
        std::fprintf(stderr, "tessera_render: unknown backend '%s' (expected: auto, osmesa, egl)\n", backendName.c_str());
        return 2;
    }
    const auto roots = tools::findRoots(root, allowed, {scene});
    if (!roots) {
        std::fprintf(stderr, "tessera_render: cannot find the project root (a folder with data/ and shaders/); pass --root\n");
        return 2;
    }
    int warnings = 0;  // logged while loading and rendering, and in the load's diagnostics
    const Logger logger([&warnings](LogLevel level, std::string_view message) {
        if (level == LogLevel::Warning) ++warnings;
        std::fprintf(stderr, "[%s] %.*s\n", level == LogLevel::Warning ? "warning" : level == LogLevel::Error ? "error" : level == LogLevel::Info ? "info" : "debug",
                     static_cast<int>(message.size()), message.data());
    });
    const auto t0 = std::chrono::steady_clock::now();
    auto headless = tools::startHeadless(*backend, *roots, logger);
    if (!headless) {
        std::fprintf(stderr, "%s", headless.diagnostics().str().c_str());
        return 1;
    }
    const double contextMs = since(t0);
    const auto t1 = std::chrono::steady_clock::now();
    auto renderer = render::Renderer::create(*headless->library, *headless->state, scene, logger, {}, camera);
    if (!renderer.diagnostics().empty()) std::fprintf(stderr, "%s", renderer.diagnostics().str().c_str());
    if (!renderer) return 1;
    for (const auto& item : renderer.diagnostics().items()) warnings += item.severity == Severity::Warning ? 1 : 0;
    const double loadMs = since(t1);
    const bool automatic = quality == "auto";
    if (automatic) quality = gl::queryDeviceInfo().llvmpipe ? "low" : "high";
    Diagnostics q = (*renderer)->setQuality(quality);
    if (automatic && q.hasErrors() && quality != "high") {  // a pipeline without that preset: as its files say
        quality = "high";
        q = (*renderer)->setQuality(quality);
    }
    if (automatic && stats)
        std::fprintf(stderr, "quality auto: %s (%s)\n", quality.c_str(),
                     quality == "low" ? "a software renderer; --quality high for the goldens' settings" : "a GPU, or a pipeline without a low preset");
    if (!q.empty()) {
        std::fprintf(stderr, "%s", q.str().c_str());
        if (q.hasErrors()) return 1;
        warnings += static_cast<int>(q.size());
    }
    for (const auto& [name, on] : switches) {
        // A switch the pipeline does not have would change nothing: say so, with the nearest name (hostile input #19).
        std::vector<std::string> names;
        for (const auto& [n, value] : (*renderer)->frame().pipeline().switches) names.push_back(n);
        if (std::find(names.begin(), names.end(), name) == names.end()) {
            const auto near = nearest(name, names);
            std::fprintf(stderr, "tessera_render: --switch %s: %s has no such switch (%s)%s\n", name.c_str(), (*renderer)->frame().pipeline().path.c_str(),
                         names.empty() ? "it has none" : ("it has " + joinList(names)).c_str(), near ? (": did you mean '" + *near + "'?").c_str() : "");
            return 2;
        }
        (*renderer)->frame().setSwitch(name, on);
    }
    render::FrameSettings frame;
    frame.width = width;
    frame.height = height;
    frame.time = time;
    const auto t2 = std::chrono::steady_clock::now();
    (*renderer)->render(frame);
    gl::finish();
    const double firstFrameMs = since(t2);
    for (int k = 2; k < frames; ++k) (*renderer)->render(frame);  // a temporal pass's history
    const auto t3 = std::chrono::steady_clock::now();
    frame.timing = render::TimingMode::Finish;
    (*renderer)->render(frame);
    gl::finish();
    const double frameMs = since(t3);
    const asset::ImageData image = (*renderer)->readOutput();
    if (werror && warnings > 0) {
        std::fprintf(stderr, "tessera_render: %d warning(s) and --werror; %s not written\n", warnings, out.c_str());
        return 1;
    }
    // A frame that raised GL errors is not a picture to hand on: reported, and nothing written.
    if (headless->debug->errorCount() > 0) {
        std::fprintf(stderr, "tessera_render: %d GL error message(s); %s not written\n", headless->debug->errorCount(), out.c_str());
        return 1;
    }
    if (!asset::writePng(out, image)) {
        std::fprintf(stderr, "%s: error: cannot write the PNG\n", out.c_str());
        return 1;
    }
    if (stats) {
        std::printf("renderer: %s | %s | backend %s\n", headless->device.renderer.c_str(), headless->device.version.c_str(),
                    headless->context->description().c_str());
        std::printf("context %.1f ms, load+compile %.1f ms (%zu effects, %zu materials), first frame %.1f ms (includes shader JIT), frame %.1f ms at %dx%d\n",
                    contextMs, loadMs, headless->library->effects().size(), headless->library->materials().size(), firstFrameMs,
                    frameMs, width, height);
        for (const auto& t : (*renderer)->frame().timings()) std::printf("  pass %-24s %8.2f ms\n", t.name.c_str(), t.cpuMs);
        std::printf("objects: %zu, object blocks uploaded this frame: %zu bytes\n", (*renderer)->scene().objects().size(),
                    (*renderer)->scene().world().bytesUploaded());
        for (const auto& c : (*renderer)->resolvedCounters())
            std::printf("  %-24s %6d wanted %6d culled %6d drawn in %5d draws, %lld triangles\n", c.pass.c_str(), c.candidates, c.culled, c.drawn, c.draws,
                        c.triangles);
        std::printf("%s\n", (*renderer)->lightReport(true).str().c_str());
    }
    std::printf("%s\n", out.c_str());
    return 0;
}
