// Depth of field, gather at full resolution (the reference for the half-resolution form, dof_half.glsl).
#define DOF_GATHER
#include "dof_common.glsl"
vec4 postMain(vec2 uv, ivec2 pixel) {
    float zc = dofLinearDepth(texelFetch(sceneDepth, pixel, 0).r);
    vec3 color = tessera_sanitize(texelFetch(sceneColor, pixel, 0).rgb);
    return vec4(dofGather(uv, color, zc, radiusScale).rgb, 1.0);
}
