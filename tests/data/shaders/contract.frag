layout(std140) uniform Material {
    vec3 tint;
    float strength;
};
uniform sampler2D colorMap;
uniform sampler2D undeclaredMap;
in vec2 uv;
out vec4 fragColor;
void main() { fragColor = vec4(tint * strength, 1.0) * texture(colorMap, uv) * texture(undeclaredMap, uv); }
