#include "bloom_blur.glsl"
#include "tessera/post_fragment.glsl"
