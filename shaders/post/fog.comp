// Compute form of fog.frag: the same fog, its `premultiplied` blend done by hand on the target read as an image
// (colour times the transmittance plus the scattered light); where nothing was drawn, the target as it was.
#include "tessera/frame.glsl"
#include "tessera/fog.glsl"
uniform sampler2D sceneDepth;
vec4 postMain(vec2 uv, ivec2 pixel) {
    vec4 target = imageLoad(tessera_output, pixel);
    float depth = texelFetch(sceneDepth, pixel, 0).r;
    if (!tessera_hasFog() || depth >= 1.0) return target;
    vec4 P = frame.inverseViewProjection * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
    vec4 fog = tessera_fog(frame.cameraPosition.xyz, P.xyz / P.w);
    // The fragment form's source is (fog.rgb, 1 - fog.a): source + target * (1 - source alpha).
    return vec4(fog.rgb + target.rgb * fog.a, (1.0 - fog.a) + target.a * fog.a);
}
#include "tessera/post_compute.glsl"
