#pragma once
// A GL 4.5 core context and the way to reach its entry points. Backends: GLFW window, EGL headless
// (device platform first, then surfaceless) and OSMesa headless. This module is the only includer of
// GLFW, EGL and OSMesa headers.
#include <memory>
#include <string>
#include <string_view>

#include "tessera/core/log.hpp"
#include "tessera/core/result.hpp"

namespace tessera::platform {

using GlProc = void (*)();
using GlProcLoader = GlProc (*)(const char* name);

enum class Backend { Auto, Egl, OsMesa, Window };

// "auto", "egl", "osmesa", "window"; nullopt for anything else.
[[nodiscard]] std::optional<Backend> parseBackend(std::string_view name);
[[nodiscard]] const char* backendName(Backend backend);

class Context {
public:
    virtual ~Context() = default;
    Context() = default;
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    virtual void makeCurrent() = 0;
    // Pass to the GL loader (gl::loadFunctions); entry points come from this backend's own GetProcAddress.
    [[nodiscard]] virtual GlProcLoader procLoader() const = 0;
    [[nodiscard]] virtual Backend backend() const = 0;
    // Human-readable: "egl-device", "egl-surfaceless", "osmesa", "glfw".
    [[nodiscard]] virtual std::string description() const = 0;
    // Headless contexts have no default framebuffer worth drawing to: render into a framebuffer object.
    [[nodiscard]] virtual bool headless() const = 0;
};

struct HeadlessOptions {
    Backend backend = Backend::Auto;  // Auto: $TESSERA_BACKEND, else EGL, else OSMesa
    bool debug = true;                // request a debug context (KHR_debug output)
};

// Auto tries EGL (device, then surfaceless) and then OSMesa, and says in the diagnostics what each refused.
// Keeps freed memory in the process instead of handing it back to the system after every frame (glibc: a
// fixed mmap threshold of 32 MiB, trimming above 512 MiB). A software renderer (llvmpipe) allocates and frees
// its binned scene every frame; with glibc's defaults the pages went back and were faulted in again each
// frame, half the opaque pass of 2000 small objects (docs/benchmarks.md "Many objects"). Called by every
// context constructor; harmless elsewhere; a no-op without glibc.
void keepAllocatorWarm();

[[nodiscard]] Result<std::unique_ptr<Context>> createHeadlessContext(const HeadlessOptions& options, const Logger& logger);

}  // namespace tessera::platform
