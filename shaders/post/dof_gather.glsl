// Gather depth of field in one pass (golden-angle spiral, after D. Gustafsson 2018). Near and far fields:
// a tap behind the centre may spread onto it by at most twice the centre's own blur, so an in-focus object
// in front keeps a sharp edge over a blurred background, and a sharp background never leaks into blurred
// foreground; a blurred tap in front spreads over what lies behind it, as a real lens does.
#include "dof_common.glsl"
vec4 postMain(vec2 uv, ivec2 pixel) {
    vec2 texel = 1.0 / vec2(textureSize(sceneColor, 0));
    float zc = dofLinearDepth(texelFetch(sceneDepth, pixel, 0).r);
    float sc = abs(dofCoc(zc));
    vec3 color = tessera_sanitize(texelFetch(sceneColor, pixel, 0).rgb);
    float total = 1.0;
    float radius = radiusScale;
    for (float angle = 0.0; radius < maxRadius; angle += 2.39996323) {
        vec2 tc = uv + vec2(cos(angle), sin(angle)) * texel * radius;
        vec3 sampleColor = tessera_sanitize(textureLod(sceneColor, tc, 0.0).rgb);
        float zs = dofLinearDepth(textureLod(sceneDepth, tc, 0.0).r);
        float ss = abs(dofCoc(zs));
        if (zs > zc) ss = clamp(ss, 0.0, sc * 2.0);
        float m = smoothstep(radius - 0.5, radius + 0.5, ss);
        color += mix(color / total, sampleColor, m);
        total += 1.0;
        radius += radiusScale / radius;
    }
    return vec4(color / total, 1.0);
}
