// The environment as the background: the radiance along each pixel's view ray from the environment's cube
// (level 0), and the sun's disc where the sky follows a sun. Where the scene has no environment, nothing is
// drawn over the clear colour.
#include "tessera/frame.glsl"
#include "tessera/environment.glsl"
in vec2 ndc;
out vec4 fragColor;

void main() {
    if (!tessera_hasEnvironment()) discard;
    vec4 far = frame.inverseViewProjection * vec4(ndc, 1.0, 1.0);
    vec3 dir = normalize(far.xyz / far.w - frame.cameraPosition.xyz);
    vec3 color = textureLod(tessera_environmentMap, dir, 0.0).rgb * intensity;
    if (lights.sun.w <= 1.0 && dir.y > -0.01) {
        // An antialiased disc: the edge spread over one pixel's angle.
        float c = dot(dir, lights.sun.xyz);
        float pixel = max(fwidth(c), 1e-6);
        float inside = clamp((c - lights.sun.w) / pixel + 0.5, 0.0, 1.0);
        color += lights.sunRadiance.rgb * inside;
    }
    fragColor = vec4(min(color, vec3(65504.0)), 1.0);
}
