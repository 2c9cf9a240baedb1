#include "tessera/gl/loader.hpp"

#include <glad/gl.h>

namespace tessera::gl {

bool loadFunctions(ProcLoader loader) {
    const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(loader));
    if (version == 0 || GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 45) return false;
    // Context-wide state the engine never changes, set before any work: cube maps filter across their faces.
    // (It was set by the state tracker's first raster-state change, after the first environment build had
    // already prefiltered its cube without it: the first renderer in a context drew its reflections from other
    // levels than every later one, issue #33.)
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    return true;
}

DeviceInfo queryDeviceInfo() {
    auto text = [](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(glGetString(name));
        return std::string(s ? s : "");
    };
    DeviceInfo info{text(GL_VENDOR), text(GL_RENDERER), text(GL_VERSION), false, false};
    info.viewportLayerArray = GLAD_GL_ARB_shader_viewport_layer_array || GLAD_GL_AMD_vertex_shader_layer;
    info.llvmpipe = info.renderer.find("llvmpipe") != std::string::npos;
    info.nvidia = info.vendor.find("NVIDIA") != std::string::npos || info.renderer.find("NVIDIA") != std::string::npos;
    glGetIntegerv(GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS, &info.maxVertexStorageBlocks);
    glGetIntegerv(GL_NUM_PROGRAM_BINARY_FORMATS, &info.programBinaryFormats);
    glGetIntegerv(GL_MAX_PATCH_VERTICES, &info.maxPatchVertices);
    glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &info.maxTextureUnits);
    glGetIntegerv(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, &info.maxCombinedTextureUnits);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &info.maxTextureSize);
    glGetIntegerv(GL_MAX_SAMPLES, &info.maxSamples);
    return info;
}

void finish() { glFinish(); }

}  // namespace tessera::gl
