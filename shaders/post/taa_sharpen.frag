#include "taa_sharpen.glsl"
#include "tessera/post_fragment.glsl"
