// Fragment form of a post stage: the stage's body defines `vec4 postMain(vec2 uv, ivec2 pixel)`.
in vec2 uv;
out vec4 fragColor;
void main() { fragColor = postMain(uv, ivec2(gl_FragCoord.xy)); }
