// Depth of field: signed circle of confusion in pixels from linear depth (negative in front of the focus plane).
#include "tessera/frame.glsl"
#include "tessera/post_common.glsl"
uniform sampler2D sceneColor;
uniform sampler2D sceneDepth;

float dofLinearDepth(float d) {
    float n = frame.clip.x, f = frame.clip.y;
    return 2.0 * n * f / (f + n - (d * 2.0 - 1.0) * (f - n));
}
float dofCoc(float z) { return clamp((z - focusDistance) / max(focusRange, 1e-3), -1.0, 1.0) * maxRadius; }
