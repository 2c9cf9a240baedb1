#include "taa.glsl"
#include "tessera/post_compute.glsl"
