// Fragment stage of the seed material. Parameters come from data/effects/lit.effect.yaml; DEBUG_VIEW is
// its permutation axis (the shaded colour, or the normal or UV for looking at a mesh).
#include "tessera/frame.glsl"
#include "tessera/lighting.glsl"

uniform sampler2D colorMap;
uniform sampler2D normalMap;
uniform sampler2D aoMap;
uniform sampler2D roughnessMap;

in vec3 worldPosition;
in vec3 worldNormal;
in vec3 worldTangent;
in vec3 worldBitangent;
in vec2 uv;
out vec4 fragColor;

void main() {
    vec2 st = uv * uvScale;
    vec3 N = normalize(worldNormal);
    vec3 T = normalize(worldTangent - dot(worldTangent, N) * N);
    vec3 B = normalize(worldBitangent - dot(worldBitangent, N) * N - dot(worldBitangent, T) * T);
    TesseraSurface s;
    s.position = worldPosition;
    s.geometricNormal = tessera_receiverNormal(worldPosition, N);
    s.normal = N;
    if (useNormalMap) {
        vec3 t = texture(normalMap, st).xyz * 2.0 - 1.0;  // tangent space, remapped to -1..1
        t.xy *= normalStrength;
        s.normal = normalize(mat3(T, B, N) * t);
    }
    s.tangent = T;
    s.view = normalize(frame.cameraPosition.xyz - worldPosition);
    s.diffuseColor = diffuseColor * (useColorMap ? texture(colorMap, st).rgb : vec3(1.0));
    s.specularColor = specularColor;
    s.specularPower = specularPower;
    s.smoothness = useRoughnessMap ? 1.0 - texture(roughnessMap, st).r : smoothness;
    s.anisotropy = anisotropy;
    s.metallic = metallic;
    s.clearcoat = clearcoat;
    s.clearcoatPower = clearcoatPower;
    s.ambientOcclusion = useAoMap ? texture(aoMap, st).r : 1.0;
#if DEBUG_VIEW == DEBUG_VIEW_NORMAL
    fragColor = vec4(s.normal * 0.5 + 0.5, 1.0);
#elif DEBUG_VIEW == DEBUG_VIEW_UV
    fragColor = vec4(fract(st), 0.0, 1.0);
#else
    vec3 color = tessera_lightSurface(s) + s.diffuseColor * emissive;
    fragColor = vec4(color, 1.0);
#endif
}
