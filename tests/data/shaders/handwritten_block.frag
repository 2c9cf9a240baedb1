// A shader from before the Material block was generated: it declares the block itself.
layout(std140) uniform Material {
    vec4 tint;
};
out vec4 fragColor;
void main() { fragColor = tint; }
