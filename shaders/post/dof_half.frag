#include "dof_half.glsl"
#include "tessera/post_fragment.glsl"
