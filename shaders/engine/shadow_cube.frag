// Fragment stage of the cube shadow variants: stores linear distance to the light / far plane.
#include "tessera/shadow_pass.glsl"
in vec3 tessera_shadowWorld;
void main() {
    gl_FragDepth = clamp(length(tessera_shadowWorld - shadow.lightPositionFar.xyz) / shadow.lightPositionFar.w, 0.0, 1.0);
}
