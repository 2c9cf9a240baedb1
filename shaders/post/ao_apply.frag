// Multiplies the scene target by the occlusion (the pass blends with `multiply`: destination times source).
uniform sampler2D occlusion;
in vec2 uv;
out vec4 fragColor;
void main() { fragColor = vec4(texture(occlusion, uv).rgb, 1.0); }
