#include "tonemap.glsl"
#include "tessera/post_compute.glsl"
