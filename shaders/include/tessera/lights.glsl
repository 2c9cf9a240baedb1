// The light block (LightsBlock in engine/render blocks.hpp) and the one place light falloff is computed.
#ifndef TESSERA_LIGHTS_GLSL
#define TESSERA_LIGHTS_GLSL
#define TESSERA_MAX_LIGHTS 8
#define TESSERA_LIGHT_DIRECTIONAL 0
#define TESSERA_LIGHT_POINT 1
#define TESSERA_LIGHT_SPOT 2

struct TesseraLight {
    vec4 positionType;    // xyz position, w type
    vec4 directionRange;  // xyz direction the light points to, w range
    vec4 colorPower;      // rgb colour, w power
    vec4 attenuation;     // constant, linear, quadratic
    vec4 spot;            // cos(inner half angle), cos(outer half angle), shadow slot (-1 none), shadow kind (0 2D, 1 cube)
    vec4 shadowParams;    // depth bias (m), pcf radius, 1 / map size, far plane
    vec4 shadowBias;      // normal bias (texels), world size of a texel (see blocks.hpp), cascade count, first cascade
    mat4 shadowMatrix;
};

#define TESSERA_MAX_CASCADE_SLOTS 8
struct TesseraCascade {
    mat4 matrix;
    vec4 info;  // far end (view depth), world size of a texel, view depth where blending starts, array layer
};

layout(std140) uniform Lights {
    TesseraLight items[TESSERA_MAX_LIGHTS];
    ivec4 count;
    vec4 ambient;
    TesseraCascade cascades[TESSERA_MAX_CASCADE_SLOTS];
    vec4 environment;       // x: last level of the prefiltered map, w: 1 when the scene has an environment
    vec4 environmentSH[9];  // irradiance: E(n) = sum of environmentSH[i].rgb * Y_i(n) (tessera/environment.glsl)
    vec4 sun;               // xyz towards the sun the sky follows, w: cos of its disc's radius (> 1: no disc)
    vec4 sunRadiance;       // rgb: radiance of the disc
} lights;

int tessera_lightType(int i) { return int(lights.items[i].positionType.w + 0.5); }

// Direction from the surface to the light (unit) and the light's unshadowed radiance reaching P.
vec3 tessera_lightIncoming(int i, vec3 P, out vec3 L) {
    TesseraLight light = lights.items[i];
    vec3 radiance = light.colorPower.rgb * light.colorPower.w;
    int type = tessera_lightType(i);
    if (type == TESSERA_LIGHT_DIRECTIONAL) {
        L = -normalize(light.directionRange.xyz);
        return radiance;
    }
    vec3 toLight = light.positionType.xyz - P;
    float d = length(toLight);
    L = toLight / max(d, 1e-5);
    float falloff = 1.0 / max(light.attenuation.x + light.attenuation.y * d + light.attenuation.z * d * d, 1e-5);
    // Smooth window so a light's influence ends at its range (shadow maps end there too).
    float window = clamp(1.0 - pow(d / light.directionRange.w, 4.0), 0.0, 1.0);
    falloff *= window * window;
    if (type == TESSERA_LIGHT_SPOT) {
        float cosAngle = dot(-L, normalize(light.directionRange.xyz));
        falloff *= smoothstep(light.spot.y, light.spot.x, cosAngle);
    }
    return radiance * falloff;
}
#endif
