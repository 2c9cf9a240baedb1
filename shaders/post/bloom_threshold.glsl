// Bloom, step 1 (both variants): keep the pixels whose luminance is above the threshold (may exceed 1).
#include "tessera/post_common.glsl"
uniform sampler2D sceneColor;
vec4 postMain(vec2 uv, ivec2 pixel) {
    vec3 c = tessera_sanitize(texelFetch(sceneColor, pixel, 0).rgb);
    return vec4(tessera_luminance(c) > threshold ? c : vec3(0.0), 1.0);
}
