#include "dof_layered.glsl"
#include "tessera/post_compute.glsl"
