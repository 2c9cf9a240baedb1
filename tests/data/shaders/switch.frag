in vec2 uv;
out vec4 fragColor;
#if BROKEN
#error broken on purpose
#endif
void main() { fragColor = vec4(uv * gain, 0.0, 1.0); }
