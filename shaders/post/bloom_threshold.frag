#include "bloom_threshold.glsl"
#include "tessera/post_fragment.glsl"
