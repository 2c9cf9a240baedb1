// Bloom, last step (both variants): add the blurred bright pixels back over the scene.
#include "tessera/post_common.glsl"
uniform sampler2D sceneColor;
uniform sampler2D bloom;
vec4 postMain(vec2 uv, ivec2 pixel) {
    vec3 scene = tessera_sanitize(texelFetch(sceneColor, pixel, 0).rgb);
    return vec4(scene + intensity * texture(bloom, uv).rgb, 1.0);
}
