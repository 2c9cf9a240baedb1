// Depth of field, gather at half resolution: each output pixel covers 2x2 of the full-resolution input. Its centre
// is their bilinear mean and the nearest of their depths (so a blurred foreground spreads from its own edge); taps
// start two input pixels apart, a quarter of the full-resolution gather's work. The alpha is the blur radius,
// in input pixels, that dof_composite.glsl blends by.
#define DOF_GATHER
#include "dof_common.glsl"
vec4 postMain(vec2 uv, ivec2 pixel) {
    vec4 depths = textureGather(sceneDepth, uv, 0);
    float zc = dofLinearDepth(min(min(depths.x, depths.y), min(depths.z, depths.w)));
    vec3 color = tessera_sanitize(textureLod(sceneColor, uv, 0.0).rgb);
    return dofGather(uv, color, zc, 2.0 * radiusScale);
}
