#pragma once
// Loads GL entry points through the current context backend's own GetProcAddress.
#include <string>

namespace tessera::gl {

using ProcLoader = void (*(*)(const char*))();

struct DeviceInfo {
    std::string vendor;
    std::string renderer;
    std::string version;
    bool viewportLayerArray = false;  // GL_ARB_shader_viewport_layer_array or GL_AMD_vertex_shader_layer
    bool llvmpipe = false;
    bool nvidia = false;              // the vendor string names NVIDIA (method defaults measured there)
    int maxVertexStorageBlocks = 0;   // GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS (the object buffer is read in the vertex stage)
    int programBinaryFormats = 0;     // GL_NUM_PROGRAM_BINARY_FORMATS
    int maxPatchVertices = 32;        // GL_MAX_PATCH_VERTICES
    int maxTextureUnits = 16;         // GL_MAX_TEXTURE_IMAGE_UNITS
    int maxCombinedTextureUnits = 96; // GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS
    int maxTextureSize = 16384;       // GL_MAX_TEXTURE_SIZE
    int maxSamples = 4;               // GL_MAX_SAMPLES (GL 4.5 guarantees 4)
};

// Returns false when the context does not provide GL 4.5 core. Call with each new context current: it also sets
// the context-wide state the engine relies on and never changes (seamless cube-map filtering).
[[nodiscard]] bool loadFunctions(ProcLoader loader);
[[nodiscard]] DeviceInfo queryDeviceInfo();
// Waits until the context has finished all work (timing on renderers whose timer queries cannot be trusted).
void finish();

}  // namespace tessera::gl
