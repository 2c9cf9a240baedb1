// Fragment stage of the glTF metallic-roughness material (data/effects/pbr.effect.yaml). Texture reads sit
// behind their HAS_* switches, so a material without a map compiles without its fetch.
#include "tessera/frame.glsl"
#include "tessera/pbr.glsl"

uniform sampler2D baseColorTexture;
uniform sampler2D metallicRoughnessTexture;
uniform sampler2D normalTexture;
uniform sampler2D occlusionTexture;
uniform sampler2D emissiveTexture;

in vec3 worldPosition;
in vec3 worldNormal;
in vec3 worldTangent;
in vec3 worldBitangent;
in vec2 uv;
out vec4 fragColor;

void main() {
    vec4 base = baseColorFactor;
#if HAS_BASE_COLOR_TEXTURE
    base *= texture(baseColorTexture, uv);
#endif
#if ALPHA_MODE == ALPHA_MODE_MASK
    if (base.a < alphaCutoff) discard;
#endif
    float metallic = metallicFactor;
    float roughness = roughnessFactor;
#if HAS_METALLIC_ROUGHNESS_TEXTURE
    vec4 mr = texture(metallicRoughnessTexture, uv);  // glTF: G roughness, B metallic
    roughness *= mr.g;
    metallic *= mr.b;
#endif
    vec3 N = normalize(worldNormal);
    if (!gl_FrontFacing) N = -N;  // double-sided materials (cull: none) light their back faces too
    TesseraPbrSurface s;
    s.position = worldPosition;
    s.geometricNormal = tessera_receiverNormal(worldPosition, N);
#if HAS_NORMAL_TEXTURE
    vec3 T = normalize(worldTangent - dot(worldTangent, N) * N);
    vec3 B = normalize(worldBitangent - dot(worldBitangent, N) * N - dot(worldBitangent, T) * T);
    vec3 t = texture(normalTexture, uv).xyz * 2.0 - 1.0;
    t.xy *= normalScale;
    N = normalize(mat3(T, B, N) * t);
#endif
    s.normal = N;
    s.view = normalize(frame.cameraPosition.xyz - worldPosition);
    s.baseColor = base.rgb;
    s.metallic = clamp(metallic, 0.0, 1.0);
    s.perceptualRoughness = clamp(roughness, 0.0, 1.0);
    s.occlusion = 1.0;
#if HAS_OCCLUSION_TEXTURE
    s.occlusion = 1.0 + occlusionStrength * (texture(occlusionTexture, uv).r - 1.0);
#endif
    vec3 emissive = emissiveFactor * emissiveStrength;
#if HAS_EMISSIVE_TEXTURE
    emissive *= texture(emissiveTexture, uv).rgb;
#endif
    fragColor = vec4(tessera_pbrShade(s) + emissive, 1.0);
}
