#include "ao.glsl"
#include "tessera/post_compute.glsl"
