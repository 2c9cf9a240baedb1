#include "tessera/render/method_choice.hpp"

namespace tessera::render {

namespace {
// docs/benchmarks.md "Session 14": submission=cpu,gpu,cpu at 10000 objects, the frame 0.965x (H100) and 0.94x
// (H200) with the GPU's frustum test. (Session 11-13 measured the opposite on renderers that drew no clustered
// light, issue #33.)
constexpr bool kNvidiaGpuCulling = true;
constexpr bool kClusteredLighting = true;  // docs/benchmarks.md "Many lights": lighting=reference|clustered
// The depth pre-pass: on llvmpipe the temple's opaque pass took 0.75x with it (docs/benchmarks.md, temple_prepass);
// on NVIDIA (session 14) the temple's frame 0.75x at high (H100), 0.67x at medium (H200), the night market 0.89x,
// 254 PBR lights 0.95x, the glTF scene 1.02x and 10000 small objects 1.14x: on, since lit pixels drawn twice over
// cost more than the extra geometry in every scene but the synthetic one (a pipeline says depth_prepass: off).
constexpr bool kNvidiaDepthPrepass = true;
}  // namespace

using namespace describe;  // the descriptions this module builds from

MethodChoice chooseMethods(const gl::DeviceInfo& device, bool viewportLayerSupported) {
    const CubeMethod layered = viewportLayerSupported ? CubeMethod::Instanced : CubeMethod::Geometry;
    if (device.nvidia)
        return {.cube = layered, .computePost = true, .gpuCulling = kNvidiaGpuCulling, .clusteredLighting = kClusteredLighting,
                .depthPrepass = kNvidiaDepthPrepass,
                .why = "NVIDIA: instanced cube shadows, compute post stages, GPU culling and a depth pre-pass measured fastest"};
    if (device.llvmpipe)
        return {.cube = layered, .computePost = false, .gpuCulling = false, .clusteredLighting = kClusteredLighting, .depthPrepass = true,
                .why = "llvmpipe: instanced cube shadows, fragment post stages, CPU culling and a depth pre-pass measured fastest"};
    return {.cube = CubeMethod::Geometry, .computePost = false, .gpuCulling = false, .clusteredLighting = kClusteredLighting,
            .why = "unmeasured renderer: layered geometry cube shadows, fragment post stages, CPU culling"};
}

}  // namespace tessera::render
