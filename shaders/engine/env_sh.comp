// Projects the source cube (one of its small mips) onto the real spherical harmonics of bands 0-2: one
// work group sums every texel times its solid angle; texel k of the 9x1 output holds coefficient k. The
// engine convolves them with the cosine lobe (render/environment.cpp).
#include "tessera/cubemap.glsl"
layout(local_size_x = 64) in;
uniform samplerCube tessera_source;
shared vec3 partial[64][9];

void main() {
    int size = max(textureSize(tessera_source, int(level)).x, 1);
    uint t = gl_LocalInvocationID.x;
    vec3 c[9];
    for (int k = 0; k < 9; ++k) c[k] = vec3(0.0);
    int total = 6 * size * size;
    for (int i = int(t); i < total; i += 64) {
        int face = i / (size * size);
        int rest = i - face * size * size;
        vec2 st = tessera_cubeTexelSt(ivec2(rest % size, rest / size), size);
        vec3 d = tessera_cubeDirection(face, st);
        vec3 L = textureLod(tessera_source, d, level).rgb * tessera_cubeTexelSolidAngle(st, size);
        c[0] += L * 0.282095;
        c[1] += L * (0.488603 * d.y);
        c[2] += L * (0.488603 * d.z);
        c[3] += L * (0.488603 * d.x);
        c[4] += L * (1.092548 * d.x * d.y);
        c[5] += L * (1.092548 * d.y * d.z);
        c[6] += L * (0.315392 * (3.0 * d.z * d.z - 1.0));
        c[7] += L * (1.092548 * d.x * d.z);
        c[8] += L * (0.546274 * (d.x * d.x - d.y * d.y));
    }
    for (int k = 0; k < 9; ++k) partial[t][k] = c[k];
    barrier();
    if (t < 9u) {
        vec3 s = vec3(0.0);
        for (int j = 0; j < 64; ++j) s += partial[j][t];
        imageStore(tessera_output, ivec2(int(t), 0), vec4(s, 0.0));
    }
}
