#include "tessera/shadow_pass.glsl"
#include "tessera/tessellation.glsl"
layout(vertices = 4) out;

layout(std140) uniform Material {
    float amplitude;
    vec2 terrainSize;
    vec4 tessDistances;   // min distance, max distance, min factor, max factor
    int tessMode;         // 0 distance (seed), 1 screen-space edge length
    float tessEdgePixels;
    float heightOffset;
    int debugView;  // 0 shaded, 1 normal
    bool smoothing;
    int smoothRadius;
};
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
