#include "dof_half.glsl"
#include "tessera/post_compute.glsl"
