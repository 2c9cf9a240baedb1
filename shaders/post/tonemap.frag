// Exposure and a filmic curve (ACES fit by Narkowicz 2015), then sRGB encoding for an 8-bit target.
layout(std140) uniform Material {
    float exposure;
    float gamma;
};
uniform sampler2D sceneColor;
in vec2 uv;
out vec4 fragColor;

vec3 filmic(vec3 x) {
    const float a = 2.51, b = 0.03, c = 2.43, d = 0.59, e = 0.14;
    return clamp((x * (a * x + b)) / (x * (c * x + d) + e), 0.0, 1.0);
}

void main() {
    vec3 hdr = texture(sceneColor, uv).rgb;
    // Guard the chain against NaN/inf from extreme inputs: they would otherwise spread through every blur.
    hdr = clamp(hdr, vec3(0.0), vec3(65504.0));
    if (any(isnan(hdr))) hdr = vec3(0.0);
    vec3 mapped = filmic(hdr * exposure);
    fragColor = vec4(pow(mapped, vec3(1.0 / gamma)), 1.0);
}
