#include "helper.glsl"
out vec4 fragColor;
void main() { fragColor = vec4(helperColor(), 1.0); }
