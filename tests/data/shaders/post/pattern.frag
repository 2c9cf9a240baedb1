#include "pattern.glsl"
#include "tessera/post_fragment.glsl"
