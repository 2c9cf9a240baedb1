#include "tessera/shadow_pass.glsl"
#include "tessera/tessellation.glsl"
layout(vertices = 4) out;

uniform sampler2D heightMap;
uniform sampler2D colorMap;

in vec2 controlUv[];
out vec2 patchUv[];

void main() {
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    patchUv[gl_InvocationID] = controlUv[gl_InvocationID];
    tessera_forwardFace();
    if (gl_InvocationID == 0)
        tessera_quadFactors(gl_in[0].gl_Position.xyz, gl_in[1].gl_Position.xyz, gl_in[2].gl_Position.xyz, gl_in[3].gl_Position.xyz,
                            abs(amplitude) + abs(heightOffset), tessMode, tessDistances, tessEdgePixels);
}
