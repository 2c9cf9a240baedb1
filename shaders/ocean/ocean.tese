// Displaces the flat patch by the summed Gerstner waves; exact normals (or the seed's, for comparison).
#include "tessera/shadow_pass.glsl"
#include "tessera/tessellation.glsl"
#include "tessera/gerstner.glsl"
#include "ocean_material.glsl"
layout(quads, fractional_odd_spacing, ccw) in;
out vec3 worldPosition;
out vec3 worldNormal;
out float waveHeight;
flat out vec3 flatGrid;
flat out vec3 flatPosition;
flat out vec3 flatNormal;

void main() {
    vec2 t = gl_TessCoord.xy;
    precise vec3 base = tessera_patchLerp(gl_in[0].gl_Position.xyz, gl_in[1].gl_Position.xyz, gl_in[2].gl_Position.xyz, gl_in[3].gl_Position.xyz, t);
    float time = tessera_time();
    vec3 p = tessera_gerstnerPosition(base.xz, time, waves, waveShapes, waveCount);
    p.y += base.y;
    vec3 n = normalMode == 1 ? tessera_gerstnerSeedNormal(vec3(p.x, p.y - base.y, p.z), time, waves, waveShapes, waveCount)
                             : tessera_gerstnerNormal(base.xz, time, waves, waveShapes, waveCount);
    worldPosition = p;
    worldNormal = n;
    waveHeight = p.y - base.y;
    flatGrid = base;
    flatPosition = p;
    flatNormal = n;
    tessera_emitPosition(p);
}
