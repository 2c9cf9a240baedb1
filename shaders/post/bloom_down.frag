#include "bloom_down.glsl"
#include "tessera/post_fragment.glsl"
