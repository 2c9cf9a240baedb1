#include "fxaa.glsl"
#include "tessera/post_compute.glsl"
