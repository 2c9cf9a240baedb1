#pragma once
// The `auto` defaults: which cube-shadow method and which post form a renderer runs fastest, from the
// measurements in docs/benchmarks.md (each comparison run in one process on one device).
//
// | renderer            | cube shadows (vs six passes)            | post stages (vs fragment)                 |
// | ------------------- | --------------------------------------- | ----------------------------------------- |
// | NVIDIA (H200)       | instanced gl_Layer 0.71x, geometry 0.79x | compute: the temple's frame 0.56x (s. 14)  |
// | llvmpipe (Mesa 22.3)| instanced 0.86-0.88x, geometry 1.02-1.06x | fragment: compute no faster (1.0-1.5x)    |
// | anything else       | geometry (never slower than six passes where measured) | fragment (the safe form)     |
#include <string>

#include "tessera/gl/loader.hpp"
#include "tessera/render/shadow_maps.hpp"

namespace tessera::render {

struct MethodChoice {
    CubeMethod cube = CubeMethod::Geometry;
    bool computePost = false;
    bool gpuCulling = false;  // the render world's frustum test in a compute pass (GPU-driven submission)
    bool clusteredLighting = true;  // lights listed per cluster of the view (light_clusters.hpp), not every light per pixel
    bool depthPrepass = false;      // the opaque queue's depth before its colour (pipeline depth_prepass: auto)
    const char* why = "";
};

// From the device's flags (gl::queryDeviceInfo, read once per load), never from its name at the call site.
[[nodiscard]] MethodChoice chooseMethods(const gl::DeviceInfo& device, bool viewportLayerSupported);

}  // namespace tessera::render
