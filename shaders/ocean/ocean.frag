// Water: Blinn-Phong specular from every light (with shadows), foam on steep crests, and alpha from the water's
// thickness along the view ray (scene depth behind the surface) and from its height - independent of draw order.
#include "tessera/frame.glsl"
#include "tessera/lighting.glsl"
#include "ocean_material.glsl"

uniform sampler2D tessera_sceneDepth;  // depth of the opaque scene, copied before the transparent queue

in vec3 worldPosition;
in vec3 worldNormal;
in float waveHeight;
flat in vec3 flatGrid;
flat in vec3 flatPosition;
flat in vec3 flatNormal;
out vec4 fragColor;

float linearDepth(float d) {
    float n = frame.clip.x, f = frame.clip.y;
    float z = d * 2.0 - 1.0;
    return 2.0 * n * f / (f + n - z * (f - n));
}

void main() {
    if (debugView == 1) { fragColor = vec4(flatGrid, 1.0); return; }
    if (debugView == 2) { fragColor = vec4(flatPosition, 1.0); return; }
    if (debugView == 3) { fragColor = vec4(flatNormal, 1.0); return; }
    vec3 N = normalize(worldNormal);
    vec3 receiver = tessera_receiverNormal(worldPosition, N);
    vec3 V = normalize(frame.cameraPosition.xyz - worldPosition);
    vec2 screen = gl_FragCoord.xy * frame.viewport.zw;
    float behind = linearDepth(texture(tessera_sceneDepth, screen).r);
    float here = linearDepth(gl_FragCoord.z);
    float thickness = max(behind - here, 0.0);
    float depthAlpha = 1.0 - exp(-absorption * thickness);
    vec3 water = mix(shallowColor, deepColor, depthAlpha);
    // Steepness: how far the exact normal leans; crests whiten where it leans more than the threshold.
    float foam = smoothstep(foamThreshold, foamThreshold + 0.15, 1.0 - N.y) * step(0.0, waveHeight);
    vec3 albedo = mix(water, foamColor, foam);
    vec3 color = tessera_ambientLight(N) * albedo;  // the flat ambient and the environment's diffuse light
    TesseraLightLoop loop = tessera_lightsAt(worldPosition);
    for (int k = 0; k < loop.count; ++k) {
        int i = tessera_lightIndex(loop, k);
        vec3 L;
        vec3 radiance = tessera_lightIncoming(i, worldPosition, L);
        if (dot(radiance, radiance) <= 0.0) continue;
        float visibility = tessera_shadow(i, worldPosition, receiver);
        float NdotL = max(dot(N, L), 0.0);
        float spec = NdotL > 0.0 ? tessera_blinnPhong(N, L, V, specularPower) * specularStrength * (1.0 - foam) : 0.0;
        color += radiance * visibility * (albedo * NdotL + vec3(spec));
    }
    float heightTerm = clamp(0.5 - waveHeight * heightAlpha, 0.0, 1.0);
    float alpha = clamp(max(minAlpha, max(depthAlpha, foam)) + heightTerm * (1.0 - depthAlpha) * 0.3, 0.0, 1.0);
    fragColor = vec4(color, alpha);
}
