// Depth stage of the PBR material's cube shadow variants (instanced and per face): the mask mode's alpha
// test, then the engine's cube depth.
#include "tessera/pbr_inputs.glsl"
#include "tessera/shadow_cube_depth.glsl"
void main() {
    tessera_pbrAlphaTest(tessera_pbrBaseColor().a);
    tessera_writeCubeDepth();
}
