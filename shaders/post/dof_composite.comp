#include "dof_composite.glsl"
#include "tessera/post_compute.glsl"
