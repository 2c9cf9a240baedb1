// Water: a dielectric (F0 = 0.02, water's index 1.33) that mirrors the environment by Schlick's Fresnel, sun and
// light glints from the GGX lobe, a body colour absorbed with the water's thickness along the view ray (scene depth
// behind the surface), and foam where the waves bunch towards a crest (the Jacobian of the Gerstner displacement).
// Normals and foam are evaluated per pixel at the grid point, with the waves shorter than the pixel filtered out
// and turned into roughness. Premultiplied output: what lies behind shows through (1 - F) of the water that is
// not absorbed, independent of draw order.
#include "tessera/frame.glsl"
#include "tessera/lighting.glsl"
#include "tessera/environment.glsl"
#include "tessera/fog.glsl"
#include "tessera/pbr.glsl"
#include "tessera/gerstner.glsl"
#include "ocean_material.glsl"

uniform sampler2D tessera_sceneDepth;  // depth of the opaque scene, copied before the transparent queue

in vec3 worldPosition;
in vec3 gridPosition;
in float waveHeight;
flat in vec3 flatGrid;
flat in vec3 flatPosition;
out vec4 fragColor;

void main() {
    float time = tessera_time();
    if (debugView == 1) { fragColor = vec4(flatGrid, 1.0); return; }
    if (debugView == 2) { fragColor = vec4(flatPosition, 1.0); return; }
    if (debugView == 3 || debugView == 4) {  // every wave, at the vertex's grid point: the formulas themselves
        TesseraWaterSurface exact = tessera_waterSurface(flatGrid.xz, time, waves, waveShapes, waveCount, 0.0);
        fragColor = debugView == 3 ? vec4(exact.normal, 1.0) : vec4(exact.jacobian, 0.0, 0.0, 1.0);
        return;
    }
    vec2 grid = gridPosition.xz;
    float footprint = normalFilter * max(length(dFdx(grid)), length(dFdy(grid)));
    TesseraWaterSurface surface = tessera_waterSurface(grid, time, waves, waveShapes, waveCount, footprint);
    vec3 N = surface.normal;
    if (normalMode == 1) N = tessera_gerstnerSeedNormal(vec3(worldPosition.x, waveHeight, worldPosition.z), time, waves, waveShapes, waveCount);
    if (debugView == 5) { fragColor = vec4(N, surface.lostSlopeVariance); return; }
    vec3 V = normalize(frame.cameraPosition.xyz - worldPosition);
    if (dot(N, V) < 0.0) N = normalize(N - 1.01 * dot(N, V) * V);  // a normal facing away at grazing angles: turned to the viewer
    float NoV = max(dot(N, V), 1e-4);
    float a = max(roughness * roughness, 0.0);
    float a2 = a * a + surface.lostSlopeVariance;
    a = max(sqrt(a2), TESSERA_MIN_ROUGHNESS);
    float fresnel = tessera_fresnelSchlick(NoV, vec3(0.02)).x;

    // Body: thickness along the view ray (the open sea, where no surface lies behind, is deep).
    vec2 screen = gl_FragCoord.xy * frame.viewport.zw;
    float behindDepth = texture(tessera_sceneDepth, screen).r;
    float thickness = max(tessera_linearDepth(behindDepth) - tessera_linearDepth(gl_FragCoord.z), 0.0);
    float depthAlpha = behindDepth >= 1.0 ? 1.0 : 1.0 - exp(-absorption * thickness);
    vec3 water = mix(shallowColor, deepColor, depthAlpha);
    float heightTerm = clamp(0.5 - waveHeight * heightAlpha, 0.0, 1.0);
    float body = clamp(max(minAlpha, depthAlpha) + heightTerm * (1.0 - depthAlpha) * 0.3, 0.0, 1.0);
    float foam = 1.0 - smoothstep(foamJacobian.y, foamJacobian.x, surface.jacobian);

    // Reflection: the environment along the mirrored ray, kept above the horizon (a wave cannot show the sky's
    // underside), widened by the filtered roughness.
    vec3 R = reflect(-V, N);
    R = normalize(vec3(R.x, max(R.y, 0.0), R.z));
    vec3 reflected = tessera_hasEnvironment() ? tessera_environmentRadiance(R, sqrt(a)) : lights.ambient.rgb;

    vec3 receiver = tessera_receiverNormal(worldPosition, N);
    vec3 diffuseLight = tessera_ambientLight(N);
    vec3 glints = vec3(0.0);
    TesseraLightLoop loop = tessera_lightsAt(worldPosition);
    for (int k = 0; k < loop.count; ++k) {
        int i = tessera_lightIndex(loop, k);
        vec3 L;
        vec3 radiance = tessera_lightIncoming(i, worldPosition, L);
        if (dot(radiance, radiance) <= 0.0) continue;
        float NoL = dot(N, L);
        if (NoL <= 0.0) continue;
        vec3 incoming = radiance * tessera_shadow(i, worldPosition, receiver) * NoL;
        vec3 H = normalize(L + V);
        float D = tessera_distributionGgx(max(dot(N, H), 0.0), a);
        float Vis = tessera_visibilitySmithGgx(NoV, NoL, a);
        float F = tessera_fresnelSchlick(max(dot(V, H), 0.0), vec3(0.02)).x;
        glints += incoming * (D * Vis * F * specularStrength);
        diffuseLight += incoming;
    }
    vec3 lit = fresnel * reflected + glints + (1.0 - fresnel) * body * water * diffuseLight;
    float coverage = 1.0 - (1.0 - fresnel) * (1.0 - body);
    vec3 foamed = foamColor * diffuseLight;
    fragColor = vec4(mix(lit, foamed, foam), mix(coverage, 1.0, foam));
    // Fogged as the opaque scene behind it was (premultiplied: the scattered light in the share it covers).
    vec4 fog = tessera_fog(frame.cameraPosition.xyz, worldPosition);
    fragColor.rgb = min(fragColor.rgb * fog.a + fog.rgb * fragColor.a, vec3(65504.0));
}
