// The engine's layered geometry stage for `shadow_cube`: routes each world-space triangle to the cube
// faces whose frustum it can touch (gl_Layer), in one pass.
#include "tessera/shadow_pass.glsl"
layout(triangles) in;
layout(triangle_strip, max_vertices = 18) out;
out vec3 tessera_shadowWorld;

void main() {
    for (int face = 0; face < 6; ++face) {
        if ((shadow.faceInfo.y & (1 << face)) == 0) continue;
        vec4 clip[3];
        for (int i = 0; i < 3; ++i) clip[i] = shadow.faceViewProjection[face] * gl_in[i].gl_Position;
        // Per-face culling: drop the triangle when all three corners are outside the same clip plane.
        bvec3 left = bvec3(clip[0].x < -clip[0].w, clip[1].x < -clip[1].w, clip[2].x < -clip[2].w);
        bvec3 right = bvec3(clip[0].x > clip[0].w, clip[1].x > clip[1].w, clip[2].x > clip[2].w);
        bvec3 below = bvec3(clip[0].y < -clip[0].w, clip[1].y < -clip[1].w, clip[2].y < -clip[2].w);
        bvec3 above = bvec3(clip[0].y > clip[0].w, clip[1].y > clip[1].w, clip[2].y > clip[2].w);
        bvec3 behind = bvec3(clip[0].z < -clip[0].w, clip[1].z < -clip[1].w, clip[2].z < -clip[2].w);
        if (all(left) || all(right) || all(below) || all(above) || all(behind)) continue;
        for (int i = 0; i < 3; ++i) {
            gl_Layer = shadow.faceInfo.z + face;
            gl_Position = clip[i];
            tessera_shadowWorld = gl_in[i].gl_Position.xyz;
            EmitVertex();
        }
        EndPrimitive();
    }
}
