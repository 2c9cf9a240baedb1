// Displaces the interpolated patch by the heightmap: y = (2h - 1) * amplitude (SEED.md).
#include "tessera/shadow_pass.glsl"
#include "tessera/tessellation.glsl"
#include "tessera/heightmap.glsl"
layout(quads, fractional_odd_spacing, ccw) in;

uniform sampler2D heightMap;

in vec2 patchUv[];
out vec3 worldPosition;
out vec2 uv;

void main() {
    vec2 t = gl_TessCoord.xy;
    precise vec3 p = tessera_patchLerp(gl_in[0].gl_Position.xyz, gl_in[1].gl_Position.xyz, gl_in[2].gl_Position.xyz, gl_in[3].gl_Position.xyz, t);
    uv = tessera_patchLerp(patchUv[0], patchUv[1], patchUv[2], patchUv[3], t);
    float h = tessera_terrainHeight(heightMap, uv, smoothRadius);
    p.y += (2.0 * h - 1.0) * amplitude + heightOffset;
    worldPosition = p;
    tessera_emitPosition(p);
}
