#include "tonemap.glsl"
#include "tessera/post_fragment.glsl"
