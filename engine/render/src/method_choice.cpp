#include "tessera/render/method_choice.hpp"

namespace tessera::render {

namespace {
constexpr bool kNvidiaGpuCulling = false;  // docs/benchmarks.md "Many objects": submission=cpu|gpu on the H100/H200
}  // namespace

using namespace describe;  // the descriptions this module builds from

MethodChoice chooseMethods(const gl::DeviceInfo& device, bool viewportLayerSupported) {
    if (device.nvidia)
        return {viewportLayerSupported ? CubeMethod::Instanced : CubeMethod::Geometry, true, kNvidiaGpuCulling,
                "NVIDIA: instanced cube shadows and compute post stages measured fastest"};
    if (device.llvmpipe)
        return {viewportLayerSupported ? CubeMethod::Instanced : CubeMethod::Geometry, false, false,
                "llvmpipe: instanced cube shadows, fragment post stages and CPU culling measured fastest"};
    return {CubeMethod::Geometry, false, false, "unmeasured renderer: layered geometry cube shadows, fragment post stages, CPU culling"};
}

}  // namespace tessera::render
