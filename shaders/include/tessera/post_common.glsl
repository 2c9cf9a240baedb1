#ifndef TESSERA_POST_COMMON_GLSL
#define TESSERA_POST_COMMON_GLSL
float tessera_luminance(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }
// Non-finite values would spread through every blur: clamp to the half-float range, NaN to zero.
vec3 tessera_sanitize(vec3 c) {
    c = clamp(c, vec3(0.0), vec3(65504.0));
    return mix(c, vec3(0.0), bvec3(isnan(c.x) || isnan(c.y) || isnan(c.z)));
}
#endif
