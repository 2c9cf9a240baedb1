// Vertex stage of the seed material: world-space position and TBN for the fragment stage.
#include "tessera/vertex_input.glsl"
#include "tessera/object.glsl"
#include "tessera/shadow_pass.glsl"

out vec3 worldPosition;
out vec3 worldNormal;
out vec3 worldTangent;
out vec3 worldBitangent;
out vec2 uv;

void main() {
    vec4 world = object.model * vec4(inPosition, 1.0);
    worldPosition = world.xyz;
    worldNormal = normalize(mat3(object.normalMatrix) * inNormal);
    worldTangent = normalize(mat3(object.model) * inTangent);
    worldBitangent = normalize(mat3(object.model) * inBitangent);
    uv = inUv;
    tessera_emitPosition(world.xyz);
}
