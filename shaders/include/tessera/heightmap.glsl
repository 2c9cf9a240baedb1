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
#endif
