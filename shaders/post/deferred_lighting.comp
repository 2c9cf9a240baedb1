// Deferred lighting (issue #17; data/effects/deferred_lighting.effect.yaml): for each pixel a `gbuffer` variant
// wrote (tessera/gbuffer.glsl), the surface read back, its position rebuilt from depth through the camera's
// inverse view-projection, and tessera_pbrShade's lights (clustered or the reference loop, with shadows) and
// environment added to what that variant wrote (its emission). Every other pixel is left as it is: the sky,
// and objects that light themselves (terrain, the seed material, a clear coat).
#include "tessera/frame.glsl"
#include "tessera/pbr.glsl"
#include "tessera/gbuffer.glsl"

uniform sampler2D sceneColor;  // the target this pass writes: each invocation reads its own pixel before writing it
uniform sampler2D sceneDepth;
uniform sampler2D gbuffer0;
uniform sampler2D gbuffer1;
uniform sampler2D gbuffer2;

vec4 postMain(vec2 uv, ivec2 pixel) {
    vec4 color = texelFetch(sceneColor, pixel, 0);
    vec4 g2 = texelFetch(gbuffer2, pixel, 0);
    if (g2.w < 0.5) return color;
    float depth = texelFetch(sceneDepth, pixel, 0).r;
    vec4 P = frame.inverseViewProjection * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
    TesseraPbrSurface s = tessera_readGbuffer(texelFetch(gbuffer0, pixel, 0), texelFetch(gbuffer1, pixel, 0), g2);
    s.position = P.xyz / P.w;
    s.view = normalize(frame.cameraPosition.xyz - s.position);
    return vec4(color.rgb + tessera_pbrShade(s), color.a);
}
#include "tessera/post_compute.glsl"
