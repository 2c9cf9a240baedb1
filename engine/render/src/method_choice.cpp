#include "tessera/render/method_choice.hpp"

namespace tessera::render {

using namespace describe;  // the descriptions this module builds from

MethodChoice chooseMethods(const std::string& rendererName, bool viewportLayerSupported) {
    if (rendererName.find("NVIDIA") != std::string::npos)
        return {viewportLayerSupported ? CubeMethod::Instanced : CubeMethod::Geometry, true,
                "NVIDIA: instanced cube shadows and compute post stages measured fastest"};
    if (rendererName.find("llvmpipe") != std::string::npos)
        return {viewportLayerSupported ? CubeMethod::Instanced : CubeMethod::Geometry, false,
                "llvmpipe: instanced cube shadows and fragment post stages measured fastest"};
    return {CubeMethod::Geometry, false, "unmeasured renderer: layered geometry cube shadows, fragment post stages"};
}

}  // namespace tessera::render
