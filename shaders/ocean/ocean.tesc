#include "tessera/shadow_pass.glsl"
#include "tessera/tessellation.glsl"
#include "tessera/gerstner.glsl"
#include "ocean_material.glsl"
layout(vertices = 4) out;
void main() {
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    tessera_forwardFace();
    if (gl_InvocationID == 0)
        tessera_quadFactors(gl_in[0].gl_Position.xyz, gl_in[1].gl_Position.xyz, gl_in[2].gl_Position.xyz, gl_in[3].gl_Position.xyz,
                            tessera_gerstnerMaxDisplacement(waves, waveShapes, waveCount), tessMode, tessDistances, tessEdgePixels);
}
