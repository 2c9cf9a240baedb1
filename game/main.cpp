// tessera: the game. A composition root only: window and GL, the hot-reloading scene, the file watcher and
// the UI are made here and handed to the App, which runs the loop (app.cpp).
#include <cstdio>
#include <filesystem>

#include "app.hpp"
#include "tessera/gl/debug_output.hpp"
#include "tessera/gl/loader.hpp"

using namespace tessera;

int main(int argc, char** argv) {
    int exitCode = 0;
    const auto options = game::parseOptions(argc, argv, exitCode);
    if (!options) return exitCode;
    Logger logger;
    auto roots = options->root.empty() ? asset::AssetRoots::discover(std::filesystem::current_path().string())
                                       : std::optional(asset::AssetRoots(std::filesystem::absolute(options->root).string()));
    if (!roots) {
        std::fprintf(stderr, "tessera: cannot find the project root (a folder with data/ and shaders/); run from it or pass --root\n");
        return 2;
    }
    for (const std::string& folder : options->allowedRoots) roots->allow(std::filesystem::absolute(folder).string());
    roots->allowFolderOf(options->scene);
    auto window = platform::WindowContext::create({options->width, options->height, "Tessera - " + options->scene, options->vsync, true}, logger);
    if (!window) {
        std::fprintf(stderr, "%s(no display? build/bin/render draws a scene to a PNG without one)\n", window.diagnostics().str().c_str());
        return 1;
    }
    if (!gl::loadFunctions((*window)->procLoader())) {
        std::fprintf(stderr, "tessera: the window's context does not provide OpenGL 4.5 core\n");
        return 1;
    }
    gl::DebugOutput debug(logger);
    const gl::DeviceInfo device = gl::queryDeviceInfo();
    logger.info("OpenGL: " + device.renderer + " | " + device.version);

    render::HotReloader reloader({*roots, effect::capabilitiesOf(device), options->scene, nullptr, options->camera}, logger);
    if (!reloader.load()) logger.error("the scene did not load; fix the files and it loads on save");
    std::unique_ptr<asset::FileWatcher> watcher;
    if (options->watch) {
        auto created = asset::FileWatcher::create(reloader.watchFolders());
        if (created) watcher = created.take();
        else logger.warning("hot reload is off: " + created.diagnostics().str());
    }
    auto ui = ui::ImGuiLayer::create((*window)->native(), options->uiScale > 0.0f ? options->uiScale : (*window)->contentScale());
    if (!ui) {
        std::fprintf(stderr, "%s", ui.diagnostics().str().c_str());
        return 1;
    }
    game::GameOptions chosen = *options;
    // auto: low on a software renderer; on a GPU temporal AA (measured on an H200 at 1080p: the temple 8.4 ms against
    // MSAA's 13.6, and 34.8 against 26.9 dB of edge PSNR; docs/bench/nvidia/session21), falling back to the files'
    // own settings where a pipeline has no taa preset.
    if (chosen.quality == "auto") {
        chosen.quality = device.llvmpipe ? "low" : "taa";
        chosen.qualityFallback = true;
    }
    logger.info("quality preset: " + chosen.quality + (options->quality == "auto" ? " (auto: low on a software renderer, taa on a GPU)" : ""));
    game::App app(chosen, **window, reloader, watcher.get(), **ui, logger);
    return app.run();
}
