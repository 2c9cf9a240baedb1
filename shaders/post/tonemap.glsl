// Exposure and a filmic curve (ACES fit by Narkowicz 2015), then gamma for the 8-bit target.
#include "tessera/post_common.glsl"
uniform sampler2D sceneColor;

vec3 filmic(vec3 x) {
    const float a = 2.51, b = 0.03, c = 2.43, d = 0.59, e = 0.14;
    return clamp((x * (a * x + b)) / (x * (c * x + d) + e), 0.0, 1.0);
}

vec4 postMain(vec2 uv, ivec2 pixel) {
    vec3 hdr = tessera_sanitize(texture(sceneColor, uv).rgb);
    vec3 mapped = filmic(hdr * exposure);
    return vec4(pow(mapped, vec3(1.0 / gamma)), 1.0);
}
