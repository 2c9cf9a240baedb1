// Fragment stage of the cube shadow variants (tessera/shadow_cube_depth.glsl).
#include "tessera/shadow_cube_depth.glsl"
void main() { tessera_writeCubeDepth(); }
