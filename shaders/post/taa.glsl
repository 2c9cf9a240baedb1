// Temporal anti-aliasing, the resolve (written for this engine after Karis's "High quality temporal supersampling",
// SIGGRAPH 2014, and Salvi's variance notes): each frame the camera is jittered by a sub-pixel Halton (2,3) offset
// (PipelineDesc::jitterIf), so a still pixel sees a different point of its footprint every frame; averaging them
// over frames is supersampling. Moving content: each pixel's surface point is found again in the last frame from
// its depth and the last frame's view-projection (camera motion), or, where an object that moved is what the pixel
// shows, by the motion its motion variant drew (shaders/engine/motion.frag). Guards against a wrong history:
//   - disocclusion: the history also keeps each pixel's view depth (alpha); where every pixel round the point's
//     place in the last frame was nearer than the point was then, the point was hidden and its history is someone
//     else's: it is dropped;
//   - neighbourhood clamp: the history is clamped, in YCoCg, into the box of this frame's 3x3 neighbourhood, so a
//     colour the surroundings no longer have (a ghost, a change of lighting) cannot persist.
// Accumulation: the first frames average evenly (1 / (n + 1)); after that each frame weighs `feedback` where the
// point stands still and `movingFeedback` where it moves a pixel or more a frame. The output's alpha is the view
// depth the next frame's disocclusion test reads; the sharpening pass (taa_sharpen) writes alpha 1.
// Where it runs: on the tone-mapped display image (`encoded` 1: decoded from sRGB, averaged in linear light), the
// average is the one a supersampled frame would show; on linear HDR before tone mapping, a highlight seen in one
// frame of many weighs in the average by its radiance, and the tone-mapped edge comes out too bright or too dark
// (measured in tests/gl/temporal_aa_test.cpp).
#include "tessera/frame.glsl"
#include "tessera/post_common.glsl"
uniform sampler2D sceneColor;  // this frame, jittered: linear HDR, or the tone-mapped display image (`encoded`)
uniform sampler2D sceneDepth;  // its window depth
uniform sampler2D history;     // the last resolve: rgb, a = view depth
uniform sampler2D motion;      // objects that moved (the motion pass): their screen motion in NDC (xy), a = 1 where drawn
uniform sampler2D motionDepth; // and their depth, to tell whether what the motion pass drew is what this pixel shows

vec3 tessera_toYCoCg(vec3 c) { return vec3(0.25 * c.r + 0.5 * c.g + 0.25 * c.b, 0.5 * c.r - 0.5 * c.b, -0.25 * c.r + 0.5 * c.g - 0.25 * c.b); }
vec3 tessera_fromYCoCg(vec3 c) { return vec3(c.x + c.y - c.z, c.x + c.z, c.x - c.y - c.z); }

// Catmull-Rom resampling of the history (16 texels): sharper than bilinear under motion, and exactly the texel at
// a texel's centre, so a still camera reads its own pixel.
vec3 taaHistoryAt(vec2 uv, ivec2 size) {
    vec2 p = uv * vec2(size) - 0.5;
    vec2 f = fract(p);
    ivec2 base = ivec2(floor(p)) - 1;
    vec2 w[4];
    w[0] = f * (-0.5 + f * (1.0 - 0.5 * f));
    w[1] = 1.0 + f * f * (-2.5 + 1.5 * f);
    w[2] = f * (0.5 + f * (2.0 - 1.5 * f));
    w[3] = f * f * (-0.5 + 0.5 * f);
    vec3 sum = vec3(0.0);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            sum += w[i].x * w[j].y * texelFetch(history, clamp(base + ivec2(i, j), ivec2(0), size - 1), 0).rgb;
    return max(sum, vec3(0.0));
}

// This frame's colour where the blend happens: linear (sRGB-encoded input decoded, `encoded` 1).
vec3 taaCurrent(ivec2 pixel, ivec2 size) {
    vec3 c = tessera_sanitize(texelFetch(sceneColor, clamp(pixel, ivec2(0), size - 1), 0).rgb);
    if (encoded > 0.5) c = mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
    return c;
}

vec4 postMain(vec2 interpolatedUv, ivec2 pixel) {
    ivec2 size = textureSize(sceneColor, 0);
    vec2 uv = (vec2(pixel) + 0.5) / vec2(size);
    vec3 current = taaCurrent(pixel, size);
    // The 3x3 neighbourhood's box in YCoCg, narrowed to its mean +- `clipWidth` standard deviations (variance
    // clipping): a colour one neighbour of nine has, the edge of an object that just left, falls outside it.
    vec3 low = tessera_toYCoCg(current), high = low, moment1 = low, moment2 = low * low;
    for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) {
            if (i == 0 && j == 0) continue;
            vec3 c = tessera_toYCoCg(taaCurrent(pixel + ivec2(i, j), size));
            low = min(low, c);
            high = max(high, c);
            moment1 += c;
            moment2 += c * c;
        }
    vec3 mean = moment1 / 9.0, deviation = sqrt(max(moment2 / 9.0 - mean * mean, vec3(0.0)));
    low = max(low, mean - clipWidth * deviation);
    high = min(high, mean + clipWidth * deviation);
    // This pixel's surface point, and where it was in the last frame.
    float depth = texelFetch(sceneDepth, pixel, 0).r;
    vec4 world = frame.inverseViewProjection * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
    world /= world.w;
    float viewDepth = (frame.viewProjection * world).w;
    vec4 previous = frame.previousViewProjection * world;
    vec2 previousNdc = previous.xy / previous.w;
    vec2 movement = (uv * 2.0 - 1.0 - frame.temporal.xy) - previousNdc;  // unjittered NDC, this frame minus the last
    float previousDepth = previous.w;
    vec4 objectMotion = texelFetch(motion, pixel, 0);
    if (objectMotion.a > 0.5 && abs(texelFetch(motionDepth, pixel, 0).r - depth) <= 1e-5) {
        movement = objectMotion.xy;
        previousDepth = viewDepth;  // its depth then is not known: as now (a moving object's depth changes little a frame)
    }
    vec2 historyUv = uv - 0.5 * movement;
    if (frame.temporal.z < 0.5 || any(lessThan(historyUv, vec2(0.0))) || any(greaterThan(historyUv, vec2(1.0))) || previousDepth <= 0.0)
        return vec4(current, viewDepth);
    // Disoccluded: every history pixel round where the point was is nearer than the point was then: something stood
    // in front of it. A 3x3 neighbourhood, since at a still edge each pixel's depth flips between the two surfaces
    // as the jitter moves; one-sided, since a point nearer than its history (a thin rod the jitter sometimes hits)
    // was not hidden, only missed, and keeping its history is what resolves it.
    ivec2 historySize = textureSize(history, 0);
    ivec2 historyPixel = clamp(ivec2(historyUv * vec2(historySize)), ivec2(0), historySize - 1);
    bool disoccluded = true;
    for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) {
            float historyDepth = texelFetch(history, clamp(historyPixel + ivec2(i, j), ivec2(0), historySize - 1), 0).a;
            disoccluded = disoccluded && historyDepth < previousDepth * (1.0 - depthRejection);
        }
    vec3 past = tessera_toYCoCg(taaHistoryAt(historyUv, historySize));
    past = tessera_fromYCoCg(clamp(past, low, high));
    float speed = length(0.5 * movement * vec2(size));  // pixels a frame
    float weight = max(1.0 / (frame.temporal.z + 1.0), mix(feedback, movingFeedback, clamp(speed, 0.0, 1.0)));
    // Beside an object that moves otherwise than this pixel (half a pixel a frame or more apart), the history may
    // hold that object's edge as it was: the neighbourhood then still has its colour, so the clamp cannot tell. Such
    // pixels take `edgeFeedback` of this frame.
    float apart = 0.0;
    for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) {
            vec4 m = texelFetch(motion, clamp(pixel + ivec2(i, j), ivec2(0), size - 1), 0);
            if (m.a > 0.5) apart = max(apart, length(0.5 * (m.xy - movement) * vec2(size)));
        }
    if (apart >= 0.5) weight = max(weight, edgeFeedback);
    if (disoccluded) weight = 1.0;
    return vec4(mix(past, current, weight), viewDepth);
}
