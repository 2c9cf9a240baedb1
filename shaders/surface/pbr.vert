// Vertex stage of the PBR material: world position and TBN, both texture coordinate sets and the vertex colour.
#include "tessera/vertex_input.glsl"
#include "tessera/object.glsl"
#include "tessera/shadow_pass.glsl"

out vec3 worldPosition;
out vec3 worldNormal;
out vec3 worldTangent;
out vec3 worldBitangent;
out vec2 uv0;
out vec2 uv1;
out vec4 vertexColor;
#if defined(TRANSMISSION) && TRANSMISSION
flat out float objectScale;  // KHR_materials_volume: thickness and attenuation distance are in the mesh's units
#endif

void main() {
    vec4 world = object.model * vec4(inPosition, 1.0);
    worldPosition = world.xyz;
    worldNormal = normalize(mat3(object.normalMatrix) * inNormal);
    worldTangent = normalize(mat3(object.model) * inTangent);
    worldBitangent = normalize(mat3(object.model) * inBitangent);
    uv0 = inUv;
    uv1 = inUv1;
    vertexColor = inColor;
#if defined(TRANSMISSION) && TRANSMISSION
    objectScale = (length(object.model[0].xyz) + length(object.model[1].xyz) + length(object.model[2].xyz)) / 3.0;
#endif
    tessera_emitPosition(world.xyz);
}
