uniform samplerCube colorMap;
uniform sampler2D undeclaredMap;
in vec2 uv;
out vec4 fragColor;
void main() { fragColor = tint * strength * texture(colorMap, vec3(uv, 1.0)) * texture(undeclaredMap, uv); }
