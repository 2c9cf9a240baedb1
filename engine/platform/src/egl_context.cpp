// Headless EGL: the device platform first (NVIDIA without a display, Mesa's software device), then
// Mesa's surfaceless platform. libEGL is opened at run time by glad's loader, so nothing links glvnd's libGL.
#include <glad/egl.h>

#include <string>
#include <vector>

#include "context_backends.hpp"

namespace tessera::platform::detail {

namespace {

GlProc eglProc(const char* name) { return reinterpret_cast<GlProc>(eglGetProcAddress(name)); }

class EglContext final : public Context {
public:
    EglContext(EGLDisplay display, EGLContext context, std::string description)
        : mDisplay(display), mContext(context), mDescription(std::move(description)) {}
    ~EglContext() override {
        eglMakeCurrent(mDisplay, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(mDisplay, mContext);
        eglTerminate(mDisplay);
    }
    void makeCurrent() override { eglMakeCurrent(mDisplay, EGL_NO_SURFACE, EGL_NO_SURFACE, mContext); }
    [[nodiscard]] GlProcLoader procLoader() const override { return &eglProc; }
    [[nodiscard]] Backend backend() const override { return Backend::Egl; }
    [[nodiscard]] std::string description() const override { return mDescription; }
    [[nodiscard]] bool headless() const override { return true; }

private:
    EGLDisplay mDisplay;
    EGLContext mContext;
    std::string mDescription;
};

// Creates a GL 4.5 core context on an initialised display; EGL_NO_CONTEXT when it refuses.
EGLContext createCoreContext(EGLDisplay display, bool debug, std::string& why) {
    if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
        why = "eglBindAPI(EGL_OPENGL_API) failed";
        return EGL_NO_CONTEXT;
    }
    const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    // Surfaceless contexts may have no config at all; EGL_NO_CONFIG_KHR is then fine with KHR_no_config_context.
    if (eglChooseConfig(display, configAttributes, &config, 1, &count) != EGL_TRUE || count == 0) config = nullptr;
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_CONTEXT_OPENGL_DEBUG, debug ? EGL_TRUE : EGL_FALSE, EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
    if (context == EGL_NO_CONTEXT) why = "eglCreateContext(4.5 core) failed with 0x" + std::to_string(eglGetError());
    return context;
}

struct Candidate {
    EGLDisplay display;
    std::string description;
};

std::vector<Candidate> candidateDisplays() {
    std::vector<Candidate> out;
    // NVIDIA advertises EGL_EXT_device_base, which contains device_enumeration without naming it separately.
    const bool enumeration = GLAD_EGL_EXT_device_enumeration || GLAD_EGL_EXT_device_base;
    if (enumeration && GLAD_EGL_EXT_platform_device && eglQueryDevicesEXT && eglGetPlatformDisplayEXT) {
        EGLint count = 0;
        eglQueryDevicesEXT(0, nullptr, &count);
        std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count > 0 ? count : 0));
        if (count > 0 && eglQueryDevicesEXT(count, devices.data(), &count)) {
            for (EGLint i = 0; i < count; ++i) {
                EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(i)], nullptr);
                if (display != EGL_NO_DISPLAY) out.push_back({display, "egl-device " + std::to_string(i)});
            }
        }
    }
    if (GLAD_EGL_MESA_platform_surfaceless && eglGetPlatformDisplayEXT) {
        EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (display != EGL_NO_DISPLAY) out.push_back({display, "egl-surfaceless"});
    }
    return out;
}

}  // namespace

Result<std::unique_ptr<Context>> createEglContext(const HeadlessOptions& options, const Logger& logger) {
    using R = Result<std::unique_ptr<Context>>;
    if (!gladLoaderLoadEGL(EGL_NO_DISPLAY)) return R::failure({"egl"}, "cannot load libEGL.so.1 (install libegl1 and a vendor driver)");
    std::string why = "no EGL device or surfaceless display found";
    for (const Candidate& candidate : candidateDisplays()) {
        EGLint major = 0, minor = 0;
        if (eglInitialize(candidate.display, &major, &minor) != EGL_TRUE) {
            why = candidate.description + ": eglInitialize failed";
            continue;
        }
        gladLoaderLoadEGL(candidate.display);  // display extensions (surfaceless context) now known
        EGLContext context = createCoreContext(candidate.display, options.debug, why);
        if (context == EGL_NO_CONTEXT ||
            eglMakeCurrent(candidate.display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
            if (context != EGL_NO_CONTEXT) {
                why = candidate.description + ": surfaceless eglMakeCurrent failed";
                eglDestroyContext(candidate.display, context);
            }
            why = candidate.description + ": " + why;
            eglTerminate(candidate.display);
            continue;
        }
        logger.debug("EGL " + std::to_string(major) + "." + std::to_string(minor) + " context on " + candidate.description);
        return R(std::make_unique<EglContext>(candidate.display, context, candidate.description));
    }
    return R::failure({"egl"}, why);
}

}  // namespace tessera::platform::detail
