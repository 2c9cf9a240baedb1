#include "headless.hpp"

#include <cstdio>
#include <filesystem>

namespace tessera::tools {

Result<Headless> startHeadless(platform::Backend backend, const asset::AssetRoots& roots, const Logger& logger) {
    Headless h;
    auto context = platform::createHeadlessContext({backend, true}, logger);
    if (!context) return std::move(context.diagnostics());
    h.context = context.take();
    h.context->makeCurrent();
    if (!gl::loadFunctions(h.context->procLoader()))
        return Result<Headless>::failure({h.context->description()}, "the context does not provide OpenGL 4.5 core");
    h.device = gl::queryDeviceInfo();
    h.debug = std::make_unique<gl::DebugOutput>(logger);
    h.library = std::make_unique<effect::Library>(roots, effect::capabilitiesOf(h.device));
    return h;
}

std::optional<asset::AssetRoots> findRoots(const std::string& explicitRoot, const std::vector<std::string>& allowed,
                                           const std::vector<std::string>& named) {
    auto roots = explicitRoot.empty() ? asset::AssetRoots::discover(std::filesystem::current_path().string())
                                      : std::optional(asset::AssetRoots(std::filesystem::absolute(explicitRoot).string()));
    if (!roots) return roots;
    for (const std::string& folder : allowed) roots->allow(std::filesystem::absolute(folder).string());
    for (const std::string& file : named) roots->allowFolderOf(file);
    return roots;
}

bool parseSize(const std::string& text, int& width, int& height) {
    return std::sscanf(text.c_str(), "%dx%d", &width, &height) == 2 && width > 0 && height > 0 && width <= 16384 && height <= 16384;
}

}  // namespace tessera::tools
