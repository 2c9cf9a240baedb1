// Displaces the flat patch by the summed Gerstner waves, each faded out with distance (waveFade) so far patches
// carry no wave they are too coarse for. The normal and the foam are the fragment stage's (per pixel).
#include "tessera/shadow_pass.glsl"
#include "tessera/tessellation.glsl"
#include "tessera/gerstner.glsl"
#include "ocean_material.glsl"
layout(quads, fractional_odd_spacing, ccw) in;
out vec3 worldPosition;
out vec3 gridPosition;
out float waveHeight;
flat out vec3 flatGrid;
flat out vec3 flatPosition;

void main() {
    vec2 t = gl_TessCoord.xy;
    precise vec3 base = tessera_patchLerp(gl_in[0].gl_Position.xyz, gl_in[1].gl_Position.xyz, gl_in[2].gl_Position.xyz, gl_in[3].gl_Position.xyz, t);
    float time = tessera_time();
    vec4 displacing[TESSERA_MAX_WAVES] = waves;
    tessera_gerstnerFade(displacing, waveCount, distance(base, frame.cameraPosition.xyz), waveFade);
    vec3 p = tessera_gerstnerPosition(base.xz, time, displacing, waveShapes, waveCount);
    p.y += base.y;
    worldPosition = p;
    gridPosition = base;
    waveHeight = p.y - base.y;
    flatGrid = base;
    flatPosition = p;
    tessera_emitPosition(p);
}
