// Depth of field, full-resolution composite of the half-resolution gather (dof_half.glsl): where neither the pixel's
// own circle of confusion nor a blurred foreground spread over it reaches a pixel, the sharp input is kept as it is.
#include "dof_common.glsl"
uniform sampler2D blurred;
vec4 postMain(vec2 uv, ivec2 pixel) {
    vec3 sharp = tessera_sanitize(texelFetch(sceneColor, pixel, 0).rgb);
    float coc = abs(dofCoc(dofLinearDepth(texelFetch(sceneDepth, pixel, 0).r)));
    vec4 blur = textureLod(blurred, uv, 0.0);
    return vec4(mix(sharp, blur.rgb, smoothstep(0.5, 1.5, max(coc, blur.a))), 1.0);
}
