#include "bloom_composite.glsl"
#include "tessera/post_fragment.glsl"
