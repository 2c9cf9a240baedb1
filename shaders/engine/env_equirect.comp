// Environment source from an equirectangular image: level 0 of the source cube. The image's mip level is
// picked so a cube texel covers about one image texel (no aliasing when the image is larger).
#include "tessera/cubemap.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba16f) writeonly uniform imageCube tessera_cube;
uniform sampler2D tessera_equirect;

void main() {
    int size = imageSize(tessera_cube).x;
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= size || id.y >= size) return;
    vec3 d = tessera_cubeDirection(id.z, tessera_cubeTexelSt(id.xy, size));
    float c = cos(rotation), s = sin(rotation);
    d = vec3(c * d.x + s * d.z, d.y, -s * d.x + c * d.z);
    vec2 uv = tessera_equirectUv(d);
    float lod = max(log2(float(textureSize(tessera_equirect, 0).x) / (4.0 * float(size))), 0.0);
    vec3 radiance = textureLod(tessera_equirect, uv, lod).rgb * tint;
    imageStore(tessera_cube, id, vec4(clamp(radiance, vec3(0.0), vec3(65504.0)), 1.0));
}
