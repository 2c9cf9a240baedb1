#include <cstdlib>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "context_backends.hpp"
#include "tessera/platform/context.hpp"

namespace tessera::platform {

std::optional<Backend> parseBackend(std::string_view name) {
    if (name == "auto") return Backend::Auto;
    if (name == "egl") return Backend::Egl;
    if (name == "osmesa") return Backend::OsMesa;
    if (name == "window" || name == "glfw") return Backend::Window;
    return std::nullopt;
}

const char* backendName(Backend backend) {
    switch (backend) {
        case Backend::Auto: return "auto";
        case Backend::Egl: return "egl";
        case Backend::OsMesa: return "osmesa";
        case Backend::Window: return "window";
    }
    return "auto";
}

void keepAllocatorWarm() {
#if defined(__GLIBC__)
    static const bool once = [] {
        mallopt(M_MMAP_THRESHOLD, 32 << 20);
        mallopt(M_TRIM_THRESHOLD, 512 << 20);
        mallopt(M_TOP_PAD, 16 << 20);
        return true;
    }();
    (void)once;
#endif
}

Result<std::unique_ptr<Context>> createHeadlessContext(const HeadlessOptions& options, const Logger& logger) {
    keepAllocatorWarm();
    Backend backend = options.backend;
    if (backend == Backend::Auto) {
        if (const char* env = std::getenv("TESSERA_BACKEND"); env && *env) {
            const auto parsed = parseBackend(env);
            if (!parsed || *parsed == Backend::Window)
                return Result<std::unique_ptr<Context>>::failure({"TESSERA_BACKEND"},
                                                                 std::string("unknown headless backend '") + env + "' (expected: auto, egl, osmesa)");
            backend = *parsed;
        }
    }
    Diagnostics why;
    if (backend == Backend::Egl || backend == Backend::Auto) {
        auto egl = detail::createEglContext(options, logger);
        if (egl || backend == Backend::Egl) return egl;
        why.append(egl.diagnostics());
    }
    if (backend == Backend::OsMesa || backend == Backend::Auto) {
        auto osmesa = detail::createOsMesaContext(options, logger);
        if (osmesa || backend == Backend::OsMesa) return osmesa;
        why.append(osmesa.diagnostics());
    }
    if (!why.hasErrors()) why.error({}, std::string("headless backend '") + backendName(backend) + "' is not available");
    return why;
}

}  // namespace tessera::platform
