#include "dof_gather.glsl"
#include "tessera/post_compute.glsl"
