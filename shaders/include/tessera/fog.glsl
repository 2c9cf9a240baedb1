// Height fog lit by the environment (the scene's `environment.fog`, describe::Fog). Extinction per metre at
// height h: density e^(-(h - height) / falloff). Along a segment from C to P (length d, rise dy) the optical depth
// has a closed form: density d e^(-(C.y - height) / falloff) (1 - e^(-dy / falloff)) / (dy / falloff).
// The light it scatters towards the eye is the environment's radiance at the horizon in the view's direction
// (the sky itself above it), so whatever lies far away fades into the sky behind it.
#ifndef TESSERA_FOG_GLSL
#define TESSERA_FOG_GLSL
#include "tessera/environment.glsl"

bool tessera_hasFog() { return lights.fog.w > 0.5; }

float tessera_fogOpticalDepth(vec3 from, vec3 to) {
    float d = length(to - from);
    float k = lights.fog.z;
    if (k <= 0.0) return lights.fog.x * d;
    float x = (to.y - from.y) * k;
    // (1 - e^-x) / x, by its series near 0 where the quotient loses its digits
    float g = abs(x) < 1e-3 ? 1.0 - x * (0.5 - x / 6.0) : (1.0 - exp(-x)) / x;
    return lights.fog.x * d * exp(min(-(from.y - lights.fog.y) * k, 80.0)) * g;
}

vec3 tessera_fogInscatter(vec3 dir) {
    vec3 horizon = normalize(vec3(dir.x, max(dir.y, 0.0), dir.z) + vec3(0.0, 1e-4, 0.0));
    vec3 sky = tessera_hasEnvironment() ? textureLod(tessera_environmentMap, horizon, 0.0).rgb : lights.ambient.rgb;
    return sky * lights.fogColor.rgb;
}

// What the fog adds between the eye and P (rgb) and what it lets through of P's own light (a):
// seen = P's light * a + rgb.
vec4 tessera_fog(vec3 eye, vec3 P) {
    if (!tessera_hasFog()) return vec4(0.0, 0.0, 0.0, 1.0);
    float transmittance = exp(-tessera_fogOpticalDepth(eye, P));
    return vec4(tessera_fogInscatter(normalize(P - eye)) * (1.0 - transmittance), transmittance);
}
#endif
