// Ambient occlusion from the depth buffer by horizons, in the ground-truth form of Jimenez et al. (GTAO, 2016):
// the pixel's point P and normal N are rebuilt from depth. Each of `directions` slices is the plane through the
// view vector V and one screen direction; along it, both ways, `steps` taps out to `radius` metres find the
// highest horizon on each side (points farther than the radius do not count). In the slice, with n the angle of
// N projected into it, the cosine-weighted visible arc between the horizons h0 < 0 < h1 is
// (cos n + 2 h sin n - cos(2 h - n)) / 4 for each, times the projected normal's length. The sum over the
// slices is divided by the same sum with no occluder (horizons at n -+ pi/2), so flat open ground is exactly 1
// whatever the slice count. Sky pixels, and taps on the sky or off the screen, are open.
#include "tessera/frame.glsl"
uniform sampler2D sceneDepth;

vec3 aoUnproject(vec2 position, float depth, ivec2 size) {
    vec2 ndc = position / vec2(size) * 2.0 - 1.0;
    vec4 w = frame.inverseViewProjection * vec4(ndc, depth * 2.0 - 1.0, 1.0);
    return (frame.view * vec4(w.xyz / w.w, 1.0)).xyz;  // view space: x right, y up, the camera looking down -z
}

vec3 aoPoint(ivec2 p, out bool sky) {
    ivec2 size = textureSize(sceneDepth, 0);
    bool outside = any(lessThan(p, ivec2(0))) || any(greaterThanEqual(p, size));  // off screen: unknown, counted open
    float d = texelFetch(sceneDepth, clamp(p, ivec2(0), size - 1), 0).r;
    sky = d >= 1.0 || outside;
    return aoUnproject(vec2(p) + 0.5, d, size);
}

// The point at a position between pixel centres: depth interpolated bilinearly from the four around it (exact
// on a plane, where depth is affine in screen space), so a tap lies on its slice's line, not on the nearest
// pixel beside it (an off-slice point of flat ground can stand above the slice's horizon).
vec3 aoPointAt(vec2 position, out bool sky) {
    ivec2 size = textureSize(sceneDepth, 0);
    vec2 st = position - 0.5;
    ivec2 i = ivec2(floor(st));
    vec2 f = st - vec2(i);
    if (any(lessThan(i, ivec2(0))) || any(greaterThanEqual(i + 1, size))) { sky = true; return vec3(0.0); }
    float d00 = texelFetch(sceneDepth, i, 0).r, d10 = texelFetch(sceneDepth, i + ivec2(1, 0), 0).r;
    float d01 = texelFetch(sceneDepth, i + ivec2(0, 1), 0).r, d11 = texelFetch(sceneDepth, i + ivec2(1, 1), 0).r;
    sky = max(max(d00, d10), max(d01, d11)) >= 1.0;
    float d = mix(mix(d00, d10, f.x), mix(d01, d11, f.x), f.y);
    return aoUnproject(position, d, size);
}

float aoArc(float h, float n) { return (cos(n) + 2.0 * h * sin(n) - cos(2.0 * h - n)) * 0.25; }

vec4 postMain(vec2 uv, ivec2 pixel) {
    bool sky;
    vec3 P = aoPoint(pixel, sky);
    if (sky) return vec4(1.0);
    // The normal from the neighbours on the side whose depth continues the surface (not across an edge).
    bool s0, s1, s2, s3;
    vec3 l = aoPoint(pixel - ivec2(1, 0), s0), r = aoPoint(pixel + ivec2(1, 0), s1);
    vec3 b = aoPoint(pixel - ivec2(0, 1), s2), t = aoPoint(pixel + ivec2(0, 1), s3);
    vec3 dx = (!s1 && (s0 || distance(r, P) < distance(P, l))) ? r - P : P - l;
    vec3 dy = (!s3 && (s2 || distance(t, P) < distance(P, b))) ? t - P : P - b;
    vec3 N = normalize(cross(dx, dy));
    vec3 V = normalize(-P);
    if (dot(N, V) < 0.0) N = -N;
    ivec2 size = textureSize(sceneDepth, 0);
    float radiusPixels = min(radius * frame.projection[1][1] * 0.5 * float(size.y) / max(-P.z, 1e-3), maxRadiusPixels);
    if (radiusPixels < 1.0) return vec4(1.0);
    float visible = 0.0, open = 0.0;
    for (int i = 0; i < directions; ++i) {
        float phi = (float(i) + 0.5) * 3.14159265359 / float(directions);
        vec2 omega = vec2(cos(phi), sin(phi));
        vec3 direction = vec3(omega, 0.0);
        vec3 ortho = normalize(direction - dot(direction, V) * V);
        vec3 axis = cross(ortho, V);
        vec3 projected = N - axis * dot(N, axis);
        float projectedLength = length(projected);
        if (projectedLength < 1e-5) continue;
        float n = sign(dot(ortho, projected)) * acos(clamp(dot(projected, V) / projectedLength, -1.0, 1.0));
        float cos1 = cos(n + 1.57079632679), cos0 = cos(n - 1.57079632679);  // + side, - side: the tangent plane
        for (int j = 1; j <= steps; ++j) {
            vec2 offset = omega * radiusPixels * float(j) / float(steps);
            for (int side = 0; side < 2; ++side) {
                bool tapSky;
                vec3 v = aoPointAt(vec2(pixel) + 0.5 + (side == 0 ? offset : -offset), tapSky) - P;
                float d = length(v);
                if (tapSky || d > radius || d < 1e-5) continue;
                float c = dot(v / d, V);
                if (side == 0) cos1 = max(cos1, c);
                else cos0 = max(cos0, c);
            }
        }
        float h1 = n + clamp(acos(clamp(cos1, -1.0, 1.0)) - n, -1.57079632679, 1.57079632679);
        float h0 = n + clamp(-acos(clamp(cos0, -1.0, 1.0)) - n, -1.57079632679, 1.57079632679);
        // Depth precision: `bias` radians of horizon above the tangent plane count as open.
        h1 = n + 1.57079632679 - max(n + 1.57079632679 - h1 - bias, 0.0);
        h0 = n - 1.57079632679 + max(h0 - (n - 1.57079632679) - bias, 0.0);
        h1 = max(h1, h0);
        visible += projectedLength * (aoArc(h0, n) + aoArc(h1, n));
        open += projectedLength * (aoArc(n - 1.57079632679, n) + aoArc(n + 1.57079632679, n));
    }
    float ao = open > 0.0 ? clamp(visible / open, 0.0, 1.0) : 1.0;
    return vec4(vec3(mix(1.0, ao, strength)), 1.0);
}
