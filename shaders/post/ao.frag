#include "ao.glsl"
#include "tessera/post_fragment.glsl"
