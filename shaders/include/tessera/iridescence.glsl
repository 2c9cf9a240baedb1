// KHR_materials_iridescence: the reflectance of a thin film (index filmIor, `thickness` nanometres) between air and the
// base, whose index comes from its reflectance at normal incidence. Written from Belcour and Barla 2017, "A Practical
// Extension to Microfacet Theory for the Modeling of Varying Iridescence": the film's reflectance |r|^2, with r the
// Airy sum r12 + T r23 e^{i delta} / (1 + r12 r23 e^{i delta}), is the Fourier series
//   A0 + 2 sum_m (Rs - T) b^m cos(m delta),  A0 = R12 + Rs,  Rs = T^2 R23 / (1 - R12 R23),  T = 1 - R12,  b = -r12 r23,
// per polarisation with the exact (signed) Fresnel amplitudes; each cos(m delta) integrated over the spectrum against
// the colour matching functions is the paper's Gaussian fit of their Fourier transform at m times the optical path.
// Two choices differ from the Khronos viewer's (both make a film of no thickness exactly the bare interface): the
// amplitudes are Fresnel's, not Schlick's, and the spectral terms are scaled so that a flat spectrum is grey.
// tests/gl/pbr_test.cpp checks it against a CPU sum over wavelengths of the exact Airy reflectance.
#ifndef TESSERA_IRIDESCENCE_GLSL
#define TESSERA_IRIDESCENCE_GLSL

// cos(2 pi opd / lambda) averaged over the spectrum against each linear sRGB channel, opd in nanometres: 1 at 0.
vec3 tessera_filmSpectrum(float opd) {
    const vec3 val = vec3(5.4856e-13, 4.4201e-13, 5.2481e-13);
    const vec3 pos = vec3(1.6810e+06, 1.7953e+06, 2.2084e+06);
    const vec3 var = vec3(4.3278e+09, 9.3046e+09, 6.6121e+09);
    const mat3 xyzToRec709 = mat3(3.2404542, -0.9692660, 0.0556434, -1.5371385, 1.8760108, -0.2040259, -0.4985314, 0.0415560, 1.0572252);
    const float tau = 6.28318530718;
    float phase = tau * opd * 1e-9;
    vec3 xyz = val * sqrt(tau * var) * cos(pos * phase) * exp(-phase * phase * var);
    xyz.x += 9.7470e-14 * sqrt(tau * 4.5282e+09) * cos(2.2399e+06 * phase) * exp(-4.5282e+09 * phase * phase);
    vec3 white = val * sqrt(tau * var);
    white.x += 9.7470e-14 * sqrt(tau * 4.5282e+09);
    return (xyzToRec709 * xyz) / (xyzToRec709 * white);
}

// The film's reflectance for one polarisation: r12 at the air-film interface, r23 (per channel) at the film-base one.
vec3 tessera_filmAiry(float r12, vec3 r23, vec3 spectrum1, vec3 spectrum2, vec3 spectrum3) {
    float R12 = r12 * r12, T = 1.0 - R12;
    vec3 R23 = r23 * r23;
    vec3 Rs = T * T * R23 / max(1.0 - R12 * R23, 1e-5);
    vec3 b = -r12 * r23;
    vec3 c = 2.0 * (Rs - T);
    return R12 + Rs + c * b * (spectrum1 + b * (spectrum2 + b * spectrum3));  // m = 1..3 (b^4 < 2e-4 but at grazing)
}

vec3 tessera_iridescence(float filmIor, float thickness, float cosTheta1, vec3 baseF0) {
    float c1 = clamp(cosTheta1, 0.0, 1.0);
    float sin1Sq = 1.0 - c1 * c1;
    float n2 = max(filmIor, 1.0);
    float c2 = sqrt(max(1.0 - sin1Sq / (n2 * n2), 0.0));
    vec3 root = sqrt(clamp(baseF0, vec3(0.0), vec3(0.9999)));
    vec3 n3 = (1.0 + root) / (1.0 - root);
    vec3 c3 = sqrt(max(1.0 - sin1Sq / (n3 * n3), vec3(0.0)));
    // Fresnel's amplitudes (air n1 = 1): s and p polarisations.
    float r12s = (c1 - n2 * c2) / max(c1 + n2 * c2, 1e-6);
    float r12p = (n2 * c1 - c2) / max(n2 * c1 + c2, 1e-6);
    vec3 r23s = (n2 * c2 - n3 * c3) / max(n2 * c2 + n3 * c3, vec3(1e-6));
    vec3 r23p = (n3 * c2 - n2 * c3) / max(n3 * c2 + n2 * c3, vec3(1e-6));
    float opd = 2.0 * n2 * max(thickness, 0.0) * c2;
    vec3 s1 = tessera_filmSpectrum(opd), s2 = tessera_filmSpectrum(2.0 * opd), s3 = tessera_filmSpectrum(3.0 * opd);
    vec3 I = 0.5 * (tessera_filmAiry(r12s, r23s, s1, s2, s3) + tessera_filmAiry(r12p, r23p, s1, s2, s3));
    return clamp(I, vec3(0.0), vec3(1.0));
}
#endif
