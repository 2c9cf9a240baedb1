// Depth of the cube shadow variants: linear distance to the light / far plane, pushed away from the light by
// the slope bias: `slope bias` times the distance's slope across one texel, the formula GL's polygon offset
// applies to 2D maps (which does not touch a written gl_FragDepth), clamped to 8 texels' worth.
#ifndef TESSERA_SHADOW_CUBE_DEPTH_GLSL
#define TESSERA_SHADOW_CUBE_DEPTH_GLSL
#include "tessera/shadow_pass.glsl"
in vec3 tessera_shadowWorld;
void tessera_writeCubeDepth() {
    vec3 toLight = tessera_shadowWorld - shadow.lightPositionFar.xyz;
    float depth = length(toLight) / shadow.lightPositionFar.w;
    float slope = max(abs(dFdx(depth)), abs(dFdy(depth)));
    vec3 a = abs(toLight);
    float texelDepth = shadow.bias.y * max(a.x, max(a.y, a.z)) / shadow.lightPositionFar.w;
    gl_FragDepth = clamp(depth + min(shadow.bias.x * slope, 8.0 * texelDepth), 0.0, 1.0);
}
#endif
