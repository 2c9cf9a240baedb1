// Per-frame block (engine/render/include/tessera/render/blocks.hpp FrameBlock). In shadow passes viewProjection
// is the light's; view, projection, cameraViewProjection and cameraPosition stay the main camera's (tessellation
// then matches the view).
layout(std140) uniform Frame {
    mat4 view;
    mat4 projection;
    mat4 viewProjection;
    mat4 inverseViewProjection;
    mat4 cameraViewProjection;  // the main camera, also in shadow passes; never jittered
    vec4 cameraPosition;  // xyz, w = time in seconds
    vec4 viewport;        // width, height, 1/width, 1/height of the target drawn now
    vec4 cameraViewport;  // the same for the main camera's view
    vec4 clip;            // near, far, pass (0 forward, 1 shadow), unused
    mat4 previousViewProjection;  // the main camera's last frame, unjittered (temporal anti-aliasing)
    vec4 temporal;        // xy: this frame's projection offset in NDC; z: frames the history holds (0: none)
} frame;

float tessera_time() { return frame.cameraPosition.w; }

// View-space distance (positive) of a window depth in [0, 1] under the main camera's perspective projection.
float tessera_linearDepth(float d) {
    float n = frame.clip.x, f = frame.clip.y;
    return 2.0 * n * f / (f + n - (d * 2.0 - 1.0) * (f - n));
}
