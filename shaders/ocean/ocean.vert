#include "tessera/vertex_input.glsl"
#include "tessera/object.glsl"
#include "tessera/shadow_pass.glsl"
void main() { tessera_emitPosition((object.model * vec4(inPosition, 1.0)).xyz); }
