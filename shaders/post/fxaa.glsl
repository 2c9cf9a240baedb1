// Fast approximate anti-aliasing (after Lottes' FXAA 3, quality form; written for this engine): find where the
// luma changes across a pixel, which way the edge runs, how far it runs each way, and resample the pixel
// across the edge by how far it sits from the edge's nearer end; blend in a sub-pixel term for features thinner
// than a pixel. Runs on what it is given: after tone mapping, on display-encoded colour, as pipelines place it.
#include "tessera/post_common.glsl"
uniform sampler2D sceneColor;

float fxaaLuma(vec3 c) { return dot(clamp(c, 0.0, 1.0), vec3(0.299, 0.587, 0.114)); }
float fxaaLumaAt(vec2 uv) { return fxaaLuma(textureLod(sceneColor, uv, 0.0).rgb); }
float fxaaLumaOf(ivec2 pixel, ivec2 offset, ivec2 size) {
    return fxaaLuma(texelFetch(sceneColor, clamp(pixel + offset, ivec2(0), size - 1), 0).rgb);
}

vec4 postMain(vec2 interpolatedUv, ivec2 pixel) {
    ivec2 size = textureSize(sceneColor, 0);
    vec2 texel = 1.0 / vec2(size);
    // From the pixel, not the interpolated value: the edge search compares against thresholds, and the compute
    // form must take the same branches.
    vec2 uv = (vec2(pixel) + 0.5) * texel;
    vec4 centre = texelFetch(sceneColor, pixel, 0);
    float m = fxaaLuma(centre.rgb);
    float n = fxaaLumaOf(pixel, ivec2(0, 1), size), s = fxaaLumaOf(pixel, ivec2(0, -1), size);
    float e = fxaaLumaOf(pixel, ivec2(1, 0), size), w = fxaaLumaOf(pixel, ivec2(-1, 0), size);
    float highest = max(max(max(n, s), max(e, w)), m), lowest = min(min(min(n, s), min(e, w)), m);
    float contrast = highest - lowest;
    if (contrast < max(edgeThresholdMin, edgeThreshold * highest)) return centre;

    float ne = fxaaLumaOf(pixel, ivec2(1, 1), size), nw = fxaaLumaOf(pixel, ivec2(-1, 1), size);
    float se = fxaaLumaOf(pixel, ivec2(1, -1), size), sw = fxaaLumaOf(pixel, ivec2(-1, -1), size);
    // Sub-pixel: how far the centre stands out of its 3x3 neighbourhood's low-pass.
    float average = (2.0 * (n + s + e + w) + ne + nw + se + sw) / 12.0;
    float subpixel = smoothstep(0.0, 1.0, clamp(abs(average - m) / contrast, 0.0, 1.0));
    subpixel = subpixel * subpixel * subpixelStrength;

    // The edge runs horizontally when the luma changes more from row to row than from column to column.
    float rows = 2.0 * abs(n + s - 2.0 * m) + abs(ne + se - 2.0 * e) + abs(nw + sw - 2.0 * w);
    float columns = 2.0 * abs(e + w - 2.0 * m) + abs(ne + nw - 2.0 * n) + abs(se + sw - 2.0 * s);
    bool horizontal = rows >= columns;
    float positive = horizontal ? n : e, negative = horizontal ? s : w;
    float gradientPositive = abs(positive - m), gradientNegative = abs(negative - m);
    bool towardsPositive = gradientPositive >= gradientNegative;
    float across = (horizontal ? texel.y : texel.x) * (towardsPositive ? 1.0 : -1.0);
    float other = towardsPositive ? positive : negative;
    float edgeLuma = 0.5 * (m + other);
    float gradient = 0.25 * max(gradientPositive, gradientNegative);

    // Walk along the edge, on the line between the centre and the neighbour across it, to where it ends.
    vec2 along = horizontal ? vec2(texel.x, 0.0) : vec2(0.0, texel.y);
    vec2 start = uv + (horizontal ? vec2(0.0, across * 0.5) : vec2(across * 0.5, 0.0));
    vec2 up = start + along, down = start - along;
    float deltaUp = fxaaLumaAt(up) - edgeLuma, deltaDown = fxaaLumaAt(down) - edgeLuma;
    bool doneUp = abs(deltaUp) >= gradient, doneDown = abs(deltaDown) >= gradient;
    const float steps[10] = float[](1.0, 1.0, 1.0, 1.5, 2.0, 2.0, 2.0, 2.0, 4.0, 8.0);
    for (int i = 0; i < 10 && !(doneUp && doneDown); ++i) {
        if (!doneUp) {
            up += along * steps[i];
            deltaUp = fxaaLumaAt(up) - edgeLuma;
            doneUp = abs(deltaUp) >= gradient;
        }
        if (!doneDown) {
            down -= along * steps[i];
            deltaDown = fxaaLumaAt(down) - edgeLuma;
            doneDown = abs(deltaDown) >= gradient;
        }
    }
    float distanceUp = horizontal ? up.x - uv.x : up.y - uv.y;
    float distanceDown = horizontal ? uv.x - down.x : uv.y - down.y;
    bool upNearer = distanceUp < distanceDown;
    float nearest = min(distanceUp, distanceDown);
    float length = distanceUp + distanceDown;
    // Only blend when the nearer end turns the way the centre does (else the pixel is on the far side of a step).
    bool centreBelow = m < edgeLuma;
    bool endAgrees = ((upNearer ? deltaUp : deltaDown) < 0.0) != centreBelow;
    float edgeOffset = endAgrees ? 0.5 - nearest / length : 0.0;
    float offset = max(edgeOffset, subpixel);
    vec2 sampleUv = uv + (horizontal ? vec2(0.0, offset * across) : vec2(offset * across, 0.0));
    return vec4(textureLod(sceneColor, sampleUv, 0.0).rgb, centre.a);
}
