#include "tessera/render/method_choice.hpp"

namespace tessera::render {

namespace {
constexpr bool kNvidiaGpuCulling = false;  // docs/benchmarks.md "Many objects": submission=cpu|gpu on the H100/H200
constexpr bool kClusteredLighting = true;  // docs/benchmarks.md "Many lights": lighting=reference|clustered
// The depth pre-pass: on llvmpipe the temple's opaque pass took 0.75x with it (docs/benchmarks.md, temple_prepass);
// on NVIDIA unmeasured, so off.
}  // namespace

using namespace describe;  // the descriptions this module builds from

MethodChoice chooseMethods(const gl::DeviceInfo& device, bool viewportLayerSupported) {
    const CubeMethod layered = viewportLayerSupported ? CubeMethod::Instanced : CubeMethod::Geometry;
    if (device.nvidia)
        return {.cube = layered, .computePost = true, .gpuCulling = kNvidiaGpuCulling, .clusteredLighting = kClusteredLighting,
                .why = "NVIDIA: instanced cube shadows and compute post stages measured fastest"};
    if (device.llvmpipe)
        return {.cube = layered, .computePost = false, .gpuCulling = false, .clusteredLighting = kClusteredLighting, .depthPrepass = true,
                .why = "llvmpipe: instanced cube shadows, fragment post stages, CPU culling and a depth pre-pass measured fastest"};
    return {.cube = CubeMethod::Geometry, .computePost = false, .gpuCulling = false, .clusteredLighting = kClusteredLighting,
            .why = "unmeasured renderer: layered geometry cube shadows, fragment post stages, CPU culling"};
}

}  // namespace tessera::render
