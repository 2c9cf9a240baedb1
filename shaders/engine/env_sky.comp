// Environment source from the sky (tessera/sky.glsl): level 0 of the source cube, one invocation per texel.
#include "tessera/cubemap.glsl"
#include "tessera/sky.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba16f) writeonly uniform imageCube tessera_cube;

void main() {
    int size = imageSize(tessera_cube).x;
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= size || id.y >= size) return;
    vec3 dir = tessera_cubeDirection(id.z, tessera_cubeTexelSt(id.xy, size));
    vec3 radiance = tessera_skyRadiance(dir, normalize(sunDirection), turbidity, groundAlbedo) * tint;
    imageStore(tessera_cube, id, vec4(min(radiance, vec3(65504.0)), 1.0));
}
