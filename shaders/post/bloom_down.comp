#include "bloom_down.glsl"
#include "tessera/post_compute.glsl"
