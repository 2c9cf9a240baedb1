// A physically based daylight sky: Preetham, Shirley and Smits, "A Practical Analytic Model for Daylight"
// (SIGGRAPH 1999). The Perez distribution of luminance Y and chromaticity x, y for a turbidity T and the sun's
// zenith angle, converted to linear sRGB. Normalised so the zenith has luminance 1 (the scene's intensity
// scales it). Below the horizon: a ground of the given albedo lit by that sky.
#ifndef TESSERA_SKY_GLSL
#define TESSERA_SKY_GLSL

vec3 tessera_perez(float cosTheta, float gamma, float cosGamma, vec3 A, vec3 B, vec3 C, vec3 D, vec3 E) {
    return (1.0 + A * exp(B / max(cosTheta, 0.01))) * (1.0 + C * exp(D * gamma) + E * cosGamma * cosGamma);
}

// Linear sRGB radiance along `dir` (unit) for the sun towards `sun` (unit).
vec3 tessera_skyRadiance(vec3 dir, vec3 sun, float T, vec3 groundAlbedo) {
    float thetaS = acos(clamp(sun.y, 0.0, 1.0));
    vec3 A = vec3(0.1787 * T - 1.4630, -0.0193 * T - 0.2592, -0.0167 * T - 0.2608);
    vec3 B = vec3(-0.3554 * T + 0.4275, -0.0665 * T + 0.0008, -0.0950 * T + 0.0092);
    vec3 C = vec3(-0.0227 * T + 5.3251, -0.0004 * T + 0.2125, -0.0079 * T + 0.2102);
    vec3 D = vec3(0.1206 * T - 2.5771, -0.0641 * T - 0.8989, -0.0441 * T - 1.6537);
    vec3 E = vec3(-0.0670 * T + 0.3703, -0.0033 * T + 0.0452, -0.0109 * T + 0.0529);
    float t2 = thetaS * thetaS, t3 = t2 * thetaS;
    float xz = T * T * (0.00166 * t3 - 0.00375 * t2 + 0.00209 * thetaS) + T * (-0.02903 * t3 + 0.06377 * t2 - 0.03202 * thetaS + 0.00394) +
               (0.11693 * t3 - 0.21196 * t2 + 0.06052 * thetaS + 0.25886);
    float yz = T * T * (0.00275 * t3 - 0.00610 * t2 + 0.00317 * thetaS) + T * (-0.04214 * t3 + 0.08970 * t2 - 0.04153 * thetaS + 0.00516) +
               (0.15346 * t3 - 0.26756 * t2 + 0.06670 * thetaS + 0.26688);
    vec3 zenith = vec3(1.0, xz, yz);
    // Above the horizon the model itself; below, its horizon colour fading into the lit ground.
    vec3 up = vec3(dir.x, max(dir.y, 0.0), dir.z);
    up = normalize(up + vec3(0.0, 1e-3, 0.0));
    float cosGamma = clamp(dot(up, sun), -1.0, 1.0);
    float gamma = acos(cosGamma);
    vec3 ratio = tessera_perez(up.y, gamma, cosGamma, A, B, C, D, E) / tessera_perez(1.0, thetaS, cos(thetaS), A, B, C, D, E);
    vec3 Yxy = zenith * ratio;
    float Y = Yxy.x;
    vec3 XYZ = vec3(Yxy.y * Y / Yxy.z, Y, (1.0 - Yxy.y - Yxy.z) * Y / Yxy.z);
    vec3 rgb = mat3(3.2404542, -0.9692660, 0.0556434, -1.5371385, 1.8760108, -0.2040259, -0.4985314, 0.0415560, 1.0572252) * XYZ;
    rgb = max(rgb, vec3(0.0));
    if (dir.y >= 0.0) return rgb;
    // The ground: a Lambertian plane under a sky of zenith luminance 1 and the sun's share, seen through haze
    // that keeps the horizon's colour near it.
    vec3 ground = groundAlbedo * (0.6 + 2.0 * max(sun.y, 0.0)) * 0.5;
    return mix(rgb, ground, smoothstep(0.0, 0.08, -dir.y));
}
#endif
