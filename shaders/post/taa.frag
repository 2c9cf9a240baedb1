#include "taa.glsl"
#include "tessera/post_fragment.glsl"
