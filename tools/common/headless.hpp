#pragma once
// What every headless program starts with: a context from the chosen backend, GL entry points loaded
// through it, KHR_debug output to the log, and an effect library on the asset root.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tessera/asset/asset_roots.hpp"
#include "tessera/core/log.hpp"
#include "tessera/effect/library.hpp"
#include "tessera/gl/debug_output.hpp"
#include "tessera/gl/loader.hpp"
#include "tessera/gl/render_state.hpp"
#include "tessera/platform/context.hpp"

namespace tessera::tools {

struct Headless {
    std::unique_ptr<platform::Context> context;
    std::unique_ptr<gl::DebugOutput> debug;
    gl::DeviceInfo device;
    std::unique_ptr<gl::StateTracker> state = std::make_unique<gl::StateTracker>();  // the context's one tracker
    std::unique_ptr<effect::Library> library;
};

// Creates everything or returns the diagnostics (which backend refused and why).
[[nodiscard]] Result<Headless> startHeadless(platform::Backend backend, const asset::AssetRoots& roots, const Logger& logger);

// Command-line helpers shared by the tools.
// The project root (`--root`, else $TESSERA_ROOT, else found above the working directory), with the folders
// allowed on purpose (`--allow-root`) and those of the files named on the command line (`named`).
[[nodiscard]] std::optional<asset::AssetRoots> findRoots(const std::string& explicitRoot, const std::vector<std::string>& allowed = {},
                                                         const std::vector<std::string>& named = {});
[[nodiscard]] bool parseSize(const std::string& text, int& width, int& height);

}  // namespace tessera::tools
