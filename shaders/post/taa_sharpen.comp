#include "taa_sharpen.glsl"
#include "tessera/post_compute.glsl"
