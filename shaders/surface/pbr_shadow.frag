// Depth stage of the PBR material's 2D shadow variant: only the mask mode's alpha test.
#include "tessera/pbr_inputs.glsl"
void main() { tessera_pbrAlphaTest(tessera_pbrBaseColor().a); }
