// Heightmap reads for displacement. Bilinear filtering by hand from texelFetch: llvmpipe's hardware-style
// filtered fetch in the evaluation stage returned slightly different heights for the same uv in two patches
// (measured: 40-226 one-pixel cracks per view along patch edges; with this, none - tests/gl/terrain_test.cpp).
#ifndef TESSERA_HEIGHTMAP_GLSL
#define TESSERA_HEIGHTMAP_GLSL
float tessera_heightAt(sampler2D map, vec2 uv) {
    ivec2 size = textureSize(map, 0);
    precise vec2 st = clamp(uv, 0.0, 1.0) * vec2(size) - 0.5;
    ivec2 i = ivec2(floor(st));
    precise vec2 f = st - vec2(i);
    ivec2 i0 = clamp(i, ivec2(0), size - 1), i1 = clamp(i + 1, ivec2(0), size - 1);
    float h00 = texelFetch(map, ivec2(i0.x, i0.y), 0).r, h10 = texelFetch(map, ivec2(i1.x, i0.y), 0).r;
    float h01 = texelFetch(map, ivec2(i0.x, i1.y), 0).r, h11 = texelFetch(map, ivec2(i1.x, i1.y), 0).r;
    precise float h = (h00 * (1.0 - f.x) + h10 * f.x) * (1.0 - f.y) + (h01 * (1.0 - f.x) + h11 * f.x) * f.y;
    return h;
}

// The seed's smoothing, per sample: Gaussian-weighted taps through the bilinear reader, (2r + 1)^2 of them.
// Kept for comparison (bench); the default is a smoothed texture computed once (engine TextureCache).
float tessera_heightSmoothedPerSample(sampler2D map, vec2 uv, int radius) {
    vec2 texel = 1.0 / vec2(textureSize(map, 0));
    float sigma = max(0.5, float(radius) * 0.5);
    float sum = 0.0, total = 0.0;
    for (int y = -radius; y <= radius; ++y)
        for (int x = -radius; x <= radius; ++x) {
            float w = exp(-0.5 * float(x * x + y * y) / (sigma * sigma));
            sum += w * tessera_heightAt(map, uv + vec2(x, y) * texel);
            total += w;
        }
    return sum / total;
}

// What displacement and normals read: the per-sample path only when the effect asks for the seed's method.
float tessera_terrainHeight(sampler2D map, vec2 uv, int radius) {
#ifdef SMOOTH_PER_SAMPLE
#if SMOOTH_PER_SAMPLE
    return tessera_heightSmoothedPerSample(map, uv, radius);
#endif
#endif
    return tessera_heightAt(map, uv);
}
#endif
