// Displaces the interpolated patch by the heightmap: y = (2h - 1) * amplitude (SEED.md).
#include "tessera/shadow_pass.glsl"
layout(quads, fractional_odd_spacing, ccw) in;

layout(std140) uniform Material {
    float amplitude;
    vec2 terrainSize;
    vec4 tessDistances;
    int tessMode;
    float tessEdgePixels;
    float heightOffset;
};
uniform sampler2D heightMap;

in vec2 patchUv[];
out vec3 worldPosition;
out vec2 uv;

void main() {
    vec2 t = gl_TessCoord.xy;
    vec3 p = mix(mix(gl_in[0].gl_Position.xyz, gl_in[1].gl_Position.xyz, t.x), mix(gl_in[3].gl_Position.xyz, gl_in[2].gl_Position.xyz, t.x), t.y);
    uv = mix(mix(patchUv[0], patchUv[1], t.x), mix(patchUv[3], patchUv[2], t.x), t.y);
    float h = textureLod(heightMap, uv, 0.0).r;
    p.y += (2.0 * h - 1.0) * amplitude + heightOffset;
    worldPosition = p;
    tessera_emitPosition(p);
}
