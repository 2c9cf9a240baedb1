// Headless OSMesa (Mesa < 25.1 only): a 4.5 core context rendering into a client buffer we never read;
// the engine renders into its own framebuffer objects.
#include "context_backends.hpp"

#if TESSERA_HAVE_OSMESA
#include <GL/osmesa.h>

#include <vector>

namespace tessera::platform::detail {

namespace {

GlProc osmesaProc(const char* name) { return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name)); }

class OsMesaContext final : public Context {
public:
    explicit OsMesaContext(OSMesaContext context) : mContext(context), mBuffer(16 * 16 * 4) {}
    ~OsMesaContext() override { OSMesaDestroyContext(mContext); }
    void makeCurrent() override { OSMesaMakeCurrent(mContext, mBuffer.data(), GL_UNSIGNED_BYTE, 16, 16); }
    [[nodiscard]] GlProcLoader procLoader() const override { return &osmesaProc; }
    [[nodiscard]] Backend backend() const override { return Backend::OsMesa; }
    [[nodiscard]] std::string description() const override { return "osmesa"; }
    [[nodiscard]] bool headless() const override { return true; }

private:
    OSMesaContext mContext;
    std::vector<unsigned char> mBuffer;
};

}  // namespace

Result<std::unique_ptr<Context>> createOsMesaContext(const HeadlessOptions& /*options*/, const Logger& /*logger*/) {
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context) return Result<std::unique_ptr<Context>>::failure({"osmesa"}, "OSMesaCreateContextAttribs(4.5 core) failed");
    auto out = std::make_unique<OsMesaContext>(context);
    out->makeCurrent();
    return Result<std::unique_ptr<Context>>(std::unique_ptr<Context>(std::move(out)));
}

}  // namespace tessera::platform::detail

#else

namespace tessera::platform::detail {
Result<std::unique_ptr<Context>> createOsMesaContext(const HeadlessOptions&, const Logger&) {
    return Result<std::unique_ptr<Context>>::failure({"osmesa"}, "this build has no OSMesa backend (TESSERA_WITH_OSMESA=OFF)");
}
}  // namespace tessera::platform::detail

#endif
