// Depth of field: signed circle of confusion in pixels from linear depth (negative in front of the focus plane).
#include "tessera/frame.glsl"
#include "tessera/post_common.glsl"
uniform sampler2D sceneColor;
uniform sampler2D sceneDepth;

float dofLinearDepth(float d) {
    float n = frame.clip.x, f = frame.clip.y;
    return 2.0 * n * f / (f + n - (d * 2.0 - 1.0) * (f - n));
}
// Radius in pixels of the target read. A thin lens (cocScale > 0, from the camera's aperture and focal length):
// the diameter is cocScale * (z - S) / z image heights. Otherwise the seed's linear model: full blur focusRange
// metres from the focus plane.
float dofCoc(float z) {
    if (cocScale > 0.0) {
        float radius = 0.5 * cocScale * float(textureSize(sceneColor, 0).y) * (z - focusDistance) / max(z, 1e-4);
        return clamp(radius, -maxRadius, maxRadius);
    }
    return clamp((z - focusDistance) / max(focusRange, 1e-3), -1.0, 1.0) * maxRadius;
}
