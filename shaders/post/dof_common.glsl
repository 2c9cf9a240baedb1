// Depth of field: signed circle of confusion in pixels from linear depth (negative in front of the focus plane),
// and the gather both forms share.
#include "tessera/frame.glsl"
#include "tessera/post_common.glsl"
uniform sampler2D sceneColor;
uniform sampler2D sceneDepth;

float dofLinearDepth(float d) { return tessera_linearDepth(d); }
// Radius in pixels of sceneColor (full resolution). A thin lens (cocScale > 0, from the camera's aperture and focal
// length): the diameter is cocScale * (z - S) / z image heights. Otherwise the seed's linear model: full blur
// focusRange metres from the focus plane.
float dofCoc(float z) {
    if (cocScale > 0.0) {
        float radius = 0.5 * cocScale * float(textureSize(sceneColor, 0).y) * (z - focusDistance) / max(z, 1e-4);
        return clamp(radius, -maxRadius, maxRadius);
    }
    return clamp((z - focusDistance) / max(focusRange, 1e-3), -1.0, 1.0) * maxRadius;
}

#ifdef DOF_GATHER
// Gather in one pass (golden-angle spiral, after D. Gustafsson 2018) around uv, from a centre of colour `color`
// at linear depth zc; taps `step` pixels of sceneColor apart at the start, out to maxRadius. Near and far fields:
// a tap behind the centre may spread onto it by at most twice the centre's own blur, so an in-focus object in
// front keeps a sharp edge over a blurred background, and a sharp background never leaks into blurred
// foreground; a blurred tap in front spreads over what lies behind it, as a real lens does.
// Returns the colour, and in .a the blur radius at the centre: its own, or the largest a tap in front spread onto it.
vec4 dofGather(vec2 uv, vec3 color, float zc, float step) {
    vec2 texel = 1.0 / vec2(textureSize(sceneColor, 0));
    float sc = abs(dofCoc(zc));
    float spread = sc;
    float total = 1.0;
    float radius = step;
    for (float angle = 0.0; radius < maxRadius; angle += 2.39996323) {
        vec2 tc = uv + vec2(cos(angle), sin(angle)) * texel * radius;
        vec3 sampleColor = tessera_sanitize(textureLod(sceneColor, tc, 0.0).rgb);
        float zs = dofLinearDepth(textureLod(sceneDepth, tc, 0.0).r);
        float ss = abs(dofCoc(zs));
        if (zs > zc) ss = clamp(ss, 0.0, sc * 2.0);
        float m = smoothstep(radius - 0.5, radius + 0.5, ss);
        if (zs < zc) spread = max(spread, m * ss);
        color += mix(color / total, sampleColor, m);
        total += 1.0;
        radius += step / radius;
    }
    return vec4(color / total, spread);
}
#endif
