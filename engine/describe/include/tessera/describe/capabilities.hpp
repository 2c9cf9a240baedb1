#pragma once
// What the device can do, as a value: validation takes it instead of asking a GL context, so a descriptor is
// checked against a device without one (a CI machine can check for the artist's GPU).
namespace tessera::describe {

inline constexpr int kEngineTextureUnits = 8;  // units kept for the engine's samplers after an effect's own

struct Capabilities {
    // gl_Layer written from the vertex stages (GL_ARB_shader_viewport_layer_array): instanced cube shadows.
    bool viewportLayerArray = false;
    int maxPatchVertices = 32;   // GL_MAX_PATCH_VERTICES (GL 4.5 guarantees 32)
    int maxTextureUnits = 16;    // GL_MAX_TEXTURE_IMAGE_UNITS of a fragment stage (GL 4.5 guarantees 16)
    // The texture units one draw can bind: the smaller of GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS (GL 4.5 guarantees 96) and
    // the 32 the engine's state tracker keeps (gl::StateTracker). An effect's declared textures take the first units in
    // declaration order, the engine's samplers (shadows, environment, tables, scene copies: kEngineTextureUnits) the next.
    int maxCombinedTextureUnits = 32;
    int maxSamples = 4;          // GL_MAX_SAMPLES: a target asking for more MSAA samples gets this many
    int maxTextureSize = 16384;  // GL_MAX_TEXTURE_SIZE: the widest or tallest image a texture may be (GL 4.5 guarantees 16384)
};

}  // namespace tessera::describe
