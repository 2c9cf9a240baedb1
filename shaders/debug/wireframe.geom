// Geometry stage of the wireframe view: each triangle passes through with, at each corner, its distances in
// pixels to the triangle's three edges (its own two are 0, the opposite one is the triangle's height there).
// Interpolated without perspective, the fragment stage gets its distance to every edge and draws the nearest
// as an anti-aliased line: one draw, no line primitives, lines of even width at any angle.
#include "tessera/frame.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in vec3 debugWorld[];
in vec3 debugNormal[];
in vec3 debugTangent[];
noperspective out vec3 edgeDistance;

void main() {
    // Behind the camera a corner has no pixel position: such a triangle draws no edges (it is clipped anyway).
    bool projectable = gl_in[0].gl_Position.w > 1e-6 && gl_in[1].gl_Position.w > 1e-6 && gl_in[2].gl_Position.w > 1e-6;
    vec2 p[3];
    for (int i = 0; i < 3; ++i) p[i] = gl_in[i].gl_Position.xy / max(gl_in[i].gl_Position.w, 1e-6) * 0.5 * frame.viewport.xy;
    float doubleArea = abs((p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y));
    vec3 height = vec3(doubleArea / max(length(p[2] - p[1]), 1e-6), doubleArea / max(length(p[2] - p[0]), 1e-6),
                       doubleArea / max(length(p[1] - p[0]), 1e-6));
    for (int i = 0; i < 3; ++i) {
        gl_Position = gl_in[i].gl_Position;
        edgeDistance = projectable ? vec3(i == 0 ? height.x : 0.0, i == 1 ? height.y : 0.0, i == 2 ? height.z : 0.0) : vec3(1e6);
        EmitVertex();
    }
    EndPrimitive();
}
