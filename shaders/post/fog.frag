// Height fog over the opaque scene (tessera/fog.glsl), before the transparent queue, which fogs itself: the pass
// blends `premultiplied`, so the target becomes its colour times the transmittance plus the scattered light.
// Where nothing was drawn (the sky at the far plane) it adds nothing: the sky is what the fog fades into.
#include "tessera/frame.glsl"
#include "tessera/fog.glsl"
uniform sampler2D sceneDepth;
in vec2 uv;
out vec4 fragColor;
void main() {
    float depth = texelFetch(sceneDepth, ivec2(gl_FragCoord.xy), 0).r;
    if (!tessera_hasFog() || depth >= 1.0) discard;
    vec4 P = frame.inverseViewProjection * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
    vec4 fog = tessera_fog(frame.cameraPosition.xyz, P.xyz / P.w);
    fragColor = vec4(fog.rgb, 1.0 - fog.a);
}
