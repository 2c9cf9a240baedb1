// Layered reference in the spirit of the seed: the scene split into 9 depth layers by circle of confusion,
// each blurred by its distance from the in-focus layer, composited back to front. The seed rendered the
// scene 9 times; this gathers all 9 layers in one pass from the colour and depth targets (same image idea,
// kept for comparison only: it costs 9 disks of taps per pixel).
#include "dof_common.glsl"
const int kLayers = 9;
const int kTaps = 48;
int layerOf(float coc) { return clamp(int((coc / maxRadius * 0.5 + 0.5) * float(kLayers)), 0, kLayers - 1); }
vec4 postMain(vec2 uv, ivec2 pixel) {
    vec2 texel = 1.0 / vec2(textureSize(sceneColor, 0));
    vec3 result = vec3(0.0);
    for (int layer = kLayers - 1; layer >= 0; --layer) {  // far (positive circle of confusion) to near
        float centre = (float(layer) + 0.5) / float(kLayers) * 2.0 - 1.0;
        float radius = abs(centre) * maxRadius;
        vec3 sum = vec3(0.0);
        float covered = 0.0;
        int taps = radius < 1.0 ? 1 : kTaps;
        for (int i = 0; i < taps; ++i) {
            float r = taps == 1 ? 0.0 : radius * sqrt((float(i) + 0.5) / float(taps));
            float a = float(i) * 2.39996323;
            vec2 tc = uv + vec2(cos(a), sin(a)) * texel * r;
            float coc = dofCoc(dofLinearDepth(textureLod(sceneDepth, tc, 0.0).r));
            if (layerOf(coc) != layer) continue;
            sum += tessera_sanitize(textureLod(sceneColor, tc, 0.0).rgb);
            covered += 1.0;
        }
        float alpha = covered / float(taps);
        if (covered > 0.0) result = mix(result, sum / covered, alpha);
    }
    return vec4(result, 1.0);
}
