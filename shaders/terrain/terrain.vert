// Terrain control points: world-space corners of flat quad patches; the evaluation stage displaces.
#include "tessera/vertex_input.glsl"
#include "tessera/object.glsl"
#include "tessera/shadow_pass.glsl"
out vec2 controlUv;
void main() {
    controlUv = inUv;
    tessera_emitPosition((object.model * vec4(inPosition, 1.0)).xyz);
}
