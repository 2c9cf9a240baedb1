// Compute form of ao_apply.frag: the target read as an image and multiplied by the occlusion (the fragment form's
// `multiply` blend, by hand).
uniform sampler2D occlusion;
vec4 postMain(vec2 uv, ivec2 pixel) {
    vec4 target = imageLoad(tessera_output, pixel);
    return vec4(target.rgb * texture(occlusion, uv).rgb, target.a);
}
#include "tessera/post_compute.glsl"
