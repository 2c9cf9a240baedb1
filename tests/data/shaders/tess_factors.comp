// Evaluates the shared tessellation include for a list of patches so tests can compare the factors two
// neighbouring patches compute for their shared edge.
#include "tessera/tessellation.glsl"
layout(local_size_x = 1) in;
layout(std430, binding = 0) readonly buffer Patches { vec4 corners[]; };
layout(std430, binding = 1) writeonly buffer Factors { vec4 factors[]; };
layout(std430, binding = 2) writeonly buffer Culled { int culled[]; };
uniform int tessera_mode;
uniform vec4 tessera_distances;
uniform float tessera_targetPixels;
uniform float tessera_displacement;

void main() {
    uint i = gl_GlobalInvocationID.x;
    vec3 p0 = corners[i * 4u + 0u].xyz, p1 = corners[i * 4u + 1u].xyz, p2 = corners[i * 4u + 2u].xyz, p3 = corners[i * 4u + 3u].xyz;
    factors[i] = vec4(tessera_edgeFactor(p0, p3, tessera_mode, tessera_distances, tessera_targetPixels),
                      tessera_edgeFactor(p0, p1, tessera_mode, tessera_distances, tessera_targetPixels),
                      tessera_edgeFactor(p1, p2, tessera_mode, tessera_distances, tessera_targetPixels),
                      tessera_edgeFactor(p3, p2, tessera_mode, tessera_distances, tessera_targetPixels));
    vec3 lo = min(min(p0, p1), min(p2, p3)) - vec3(tessera_displacement);
    vec3 hi = max(max(p0, p1), max(p2, p3)) + vec3(tessera_displacement);
    culled[i] = tessera_boxOutsideView(lo, hi) ? 1 : 0;
}
