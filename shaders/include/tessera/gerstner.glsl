// Summed Gerstner waves (GPU Gems 1, ch. 1; SEED.md). engine/scene/include/tessera/scene/gerstner.hpp is the
// CPU reference of exactly these formulas.
#ifndef TESSERA_GERSTNER_GLSL
#define TESSERA_GERSTNER_GLSL
#define TESSERA_MAX_WAVES 8
const float TESSERA_TAU = 6.28318530718;

// wave: (direction x, direction z, amplitude, wavelength); shape: (steepness Q, phase speed, unused, unused).
// A wave with no direction or no wavelength (the zeros past the waves a material gives) is off, as in
// scene::gerstnerWaves.
bool tessera_waveIsOn(vec4 wave) { return wave.w > 0.0 && dot(wave.xy, wave.xy) > 0.0; }
vec3 tessera_gerstnerPosition(vec2 xz, float t, vec4 waves[TESSERA_MAX_WAVES], vec4 shapes[TESSERA_MAX_WAVES], int count) {
    vec3 p = vec3(xz.x, 0.0, xz.y);
    for (int i = 0; i < count; ++i) {
        if (!tessera_waveIsOn(waves[i])) continue;
        vec2 D = normalize(waves[i].xy);
        float A = waves[i].z, w = TESSERA_TAU / waves[i].w, Q = shapes[i].x, phi = shapes[i].y * w;
        float theta = w * dot(D, xz) + phi * t;
        p.x += Q * A * D.x * cos(theta);
        p.z += Q * A * D.y * cos(theta);
        p.y += A * sin(theta);
    }
    return p;
}

// The seed's closed form, evaluated at the displaced point P as the coursework did (kept for comparison:
// it drops the cross terms between waves).
vec3 tessera_gerstnerSeedNormal(vec3 P, float t, vec4 waves[TESSERA_MAX_WAVES], vec4 shapes[TESSERA_MAX_WAVES], int count) {
    vec3 n = vec3(0.0, 1.0, 0.0);
    for (int i = 0; i < count; ++i) {
        if (!tessera_waveIsOn(waves[i])) continue;
        vec2 D = normalize(waves[i].xy);
        float A = waves[i].z, w = TESSERA_TAU / waves[i].w, Q = shapes[i].x, phi = shapes[i].y * w;
        float theta = w * dot(D, P.xz) + phi * t;
        float WA = w * A, S = sin(theta), C = cos(theta);
        n.x -= D.x * WA * C;
        n.z -= D.y * WA * C;
        n.y -= Q * WA * S;
    }
    return normalize(n);
}

// The waves a point `distance` metres from the camera is displaced by: each wave's amplitude fades out between
// fade.x and fade.y wavelengths of distance (no fade where fade.y <= 0). A function of the point alone, so two
// patches sharing an edge displace it alike (no cracks). Short waves stay in the shading (tessera_waterSurface).
void tessera_gerstnerFade(inout vec4 waves[TESSERA_MAX_WAVES], int count, float distance, vec2 fade) {
    if (fade.y <= 0.0) return;
    for (int i = 0; i < count; ++i)
        if (tessera_waveIsOn(waves[i])) waves[i].z *= 1.0 - smoothstep(fade.x, fade.y, distance / waves[i].w);
}

// What a pixel sees of the water at grid point xz: the normal (with footprint 0 the exact one: the cross product of
// the exact partial derivatives of the summed position, as scene::gerstnerNormal computes it on the CPU), the Jacobian of the horizontal displacement
// (1 on still water; below 1 where the surface bunches towards a crest, 0 where it would fold: foam) and the
// slope variance of the waves too short for the pixel. `footprint` is the grid distance one pixel spans (0: every
// wave kept): a wave fades out between 4 and 2 pixels per wavelength, and what it took away, (A w)^2 / 2 per wave,
// widens the specular lobe instead (added to GGX alpha^2), so distant water turns rough, not noisy.
struct TesseraWaterSurface {
    vec3 normal;
    float jacobian;
    float lostSlopeVariance;
};
TesseraWaterSurface tessera_waterSurface(vec2 xz, float t, vec4 waves[TESSERA_MAX_WAVES], vec4 shapes[TESSERA_MAX_WAVES], int count, float footprint) {
    vec3 dx = vec3(1.0, 0.0, 0.0), dz = vec3(0.0, 0.0, 1.0);
    float lost = 0.0;
    for (int i = 0; i < count; ++i) {
        if (!tessera_waveIsOn(waves[i])) continue;
        vec2 D = normalize(waves[i].xy);
        float A = waves[i].z, w = TESSERA_TAU / waves[i].w, Q = shapes[i].x, phi = shapes[i].y * w;
        float keep = 1.0 - smoothstep(0.25, 0.5, footprint / waves[i].w);
        lost += (1.0 - keep * keep) * 0.5 * (A * w) * (A * w);
        A *= keep;
        float theta = w * dot(D, xz) + phi * t;
        float s = sin(theta), c = cos(theta);
        dx += vec3(-Q * A * D.x * w * D.x * s, A * w * D.x * c, -Q * A * D.y * w * D.x * s);
        dz += vec3(-Q * A * D.x * w * D.y * s, A * w * D.y * c, -Q * A * D.y * w * D.y * s);
    }
    TesseraWaterSurface surface;
    surface.normal = normalize(cross(dz, dx));
    surface.jacobian = dx.x * dz.z - dx.z * dz.x;
    surface.lostSlopeVariance = lost;
    return surface;
}

float tessera_gerstnerMaxDisplacement(vec4 waves[TESSERA_MAX_WAVES], vec4 shapes[TESSERA_MAX_WAVES], int count) {
    float m = 0.0;
    for (int i = 0; i < count; ++i) m += waves[i].z * (1.0 + abs(shapes[i].x));
    return m;
}
#endif
