#include "pattern.glsl"
#include "tessera/post_compute.glsl"
