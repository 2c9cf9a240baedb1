// Vertex stage of the debug views (data/effects/debug): the world-space position, normal and tangent of each
// vertex for the geometry stage, which draws what the view shows. The position is projected exactly as the
// surface effects project theirs (tessera_emitPosition), so the overlay lies on the shaded surface.
#include "tessera/vertex_input.glsl"
#include "tessera/object.glsl"
#include "tessera/shadow_pass.glsl"

out vec3 debugWorld;
out vec3 debugNormal;
out vec3 debugTangent;

vec3 unitOrZero(vec3 v) { return dot(v, v) > 1e-12 ? normalize(v) : vec3(0.0); }

void main() {
    vec4 world = object.model * vec4(inPosition, 1.0);
    debugWorld = world.xyz;
    debugNormal = unitOrZero(mat3(object.normalMatrix) * inNormal);
    debugTangent = unitOrZero(mat3(object.model) * inTangent);
    tessera_emitPosition(world.xyz);
}
