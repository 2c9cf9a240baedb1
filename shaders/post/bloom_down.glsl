// Bloom fast path, down: a 4x4 box from four bilinear taps of the level above (half resolution each step).
#include "tessera/post_common.glsl"
uniform sampler2D source;
vec4 postMain(vec2 uv, ivec2 pixel) {
    vec2 texel = 1.0 / vec2(textureSize(source, 0));
    vec3 c = texture(source, uv + texel * vec2(-1.0, -1.0)).rgb + texture(source, uv + texel * vec2(1.0, -1.0)).rgb +
             texture(source, uv + texel * vec2(-1.0, 1.0)).rgb + texture(source, uv + texel * vec2(1.0, 1.0)).rgb;
    return vec4(c * 0.25, 1.0);
}
