#include "bloom_up.glsl"
#include "tessera/post_compute.glsl"
