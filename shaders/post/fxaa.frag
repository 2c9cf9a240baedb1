#include "fxaa.glsl"
#include "tessera/post_fragment.glsl"
