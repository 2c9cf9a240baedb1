// Per-pixel normals from the heightmap's rate of change; colour map; diffuse light and shadows, no specular.
#include "tessera/lighting.glsl"
#include "tessera/heightmap.glsl"

uniform sampler2D heightMap;
uniform sampler2D colorMap;

in vec3 worldPosition;
in vec2 uv;
out vec4 fragColor;

vec3 terrainNormal(vec2 st) {
    vec2 texel = 1.0 / vec2(textureSize(heightMap, 0));
    float hl = tessera_terrainHeight(heightMap, st - vec2(texel.x, 0.0), smoothRadius);
    float hr = tessera_terrainHeight(heightMap, st + vec2(texel.x, 0.0), smoothRadius);
    float hd = tessera_terrainHeight(heightMap, st - vec2(0.0, texel.y), smoothRadius);
    float hu = tessera_terrainHeight(heightMap, st + vec2(0.0, texel.y), smoothRadius);
    // Tangent along +U (+x), bitangent along +V (-z in the engine's patch grid).
    vec3 T = vec3(2.0 * texel.x * terrainSize.x, 2.0 * amplitude * (hr - hl), 0.0);
    vec3 B = vec3(0.0, 2.0 * amplitude * (hu - hd), -2.0 * texel.y * terrainSize.y);
    return normalize(cross(T, B));
}

void main() {
    vec3 N = terrainNormal(uv);
    if (debugView == 1) { fragColor = vec4(N, 1.0); return; }
    vec3 albedo = texture(colorMap, uv).rgb;
    fragColor = vec4(tessera_lightDiffuse(worldPosition, N, albedo), 1.0);
}
