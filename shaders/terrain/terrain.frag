// Per-pixel normals from the heightmap's rate of change; the colour map (the island's large-scale colour), made
// finer by tiling detail: grass and sand projected from above, rock on steep slopes projected along all three
// axes (triplanar, no stretching on cliffs), with the rock's relief as a detail normal. The detail fades out with
// distance (detailFade) where it would only shimmer. Diffuse light and shadows, no specular.
#include "tessera/frame.glsl"
#include "tessera/lighting.glsl"
#include "tessera/heightmap.glsl"

uniform sampler2D heightMap;
uniform sampler2D colorMap;
uniform sampler2D detailMap;
uniform sampler2D detailNormalMap;

in vec3 worldPosition;
in vec2 uv;
out vec4 fragColor;

vec3 terrainNormal(vec2 st) {
    vec2 texel = 1.0 / vec2(textureSize(heightMap, 0));
    float hl = tessera_terrainHeight(heightMap, st - vec2(texel.x, 0.0), smoothRadius);
    float hr = tessera_terrainHeight(heightMap, st + vec2(texel.x, 0.0), smoothRadius);
    float hd = tessera_terrainHeight(heightMap, st - vec2(0.0, texel.y), smoothRadius);
    float hu = tessera_terrainHeight(heightMap, st + vec2(0.0, texel.y), smoothRadius);
    // Tangent along +U (+x), bitangent along +V (-z in the engine's patch grid).
    vec3 T = vec3(2.0 * texel.x * terrainSize.x, 2.0 * amplitude * (hr - hl), 0.0);
    vec3 B = vec3(0.0, 2.0 * amplitude * (hu - hd), -2.0 * texel.y * terrainSize.y);
    return normalize(cross(T, B));
}

// Which detail a point takes: rock where the ground is steeper than rockSlope (N.y from x down to y), sand where the
// height map is below sandLevel (from y down to x: the colour map's own shore, so the sand's ripples stay off the grass
// whatever the amplitude), grass elsewhere. Weights sum to 1.
vec3 detailWeights(vec3 N, float level) {
    float rock = 1.0 - smoothstep(rockSlope.y, rockSlope.x, N.y);
    float sand = (1.0 - smoothstep(sandLevel.x, sandLevel.y, level)) * (1.0 - rock);
    return vec3(1.0 - rock - sand, rock, sand);
}

// Whiteout blend of the three projections' tangent-space normals onto the geometric normal (after B. Golus).
vec3 triplanarNormal(vec3 P, vec3 N, vec3 blend) {
    vec2 scale = vec2(1.0 / detailScale);
    vec3 tx = texture(detailNormalMap, P.zy * scale).xyz * 2.0 - 1.0;
    vec3 ty = texture(detailNormalMap, P.xz * scale).xyz * 2.0 - 1.0;
    vec3 tz = texture(detailNormalMap, P.xy * scale).xyz * 2.0 - 1.0;
    vec3 nx = vec3(tx.xy + N.zy, abs(tx.z) * N.x);
    vec3 ny = vec3(ty.xy + N.xz, abs(ty.z) * N.y);
    vec3 nz = vec3(tz.xy + N.xy, abs(tz.z) * N.z);
    return normalize(nx.zyx * blend.x + ny.xzy * blend.y + nz.xyz * blend.z);
}

void main() {
    vec3 N = terrainNormal(uv);
    if (debugView == 1) { fragColor = vec4(N, 1.0); return; }
    vec3 albedo = texture(colorMap, uv).rgb;
#if defined(TERRAIN_DETAIL) && TERRAIN_DETAIL
    // A compile-time switch: llvmpipe runs both sides of a branch, so the low preset compiles the detail out.
    {
        vec3 weights = detailWeights(N, tessera_terrainHeight(heightMap, uv, smoothRadius));
        float fade = detailStrength * (1.0 - smoothstep(detailFade.x, detailFade.y, distance(frame.cameraPosition.xyz, worldPosition)));
        if (debugView == 2) { fragColor = vec4(weights.y, weights.z, fade, 1.0); return; }
        vec3 above = texture(detailMap, worldPosition.xz / detailScale).rgb;
        float rock = above.g;
        vec3 detailed;
        if (weights.y > 0.0) {  // rock: all three projections, so cliffs are not stretched
            vec3 blend = pow(abs(N), vec3(4.0));
            blend /= blend.x + blend.y + blend.z;
            rock = dot(vec3(texture(detailMap, worldPosition.zy / detailScale).g, above.g, texture(detailMap, worldPosition.xy / detailScale).g), blend);
            detailed = triplanarNormal(worldPosition, N, blend);
        } else {  // grass and sand: from above only
            vec3 t = texture(detailNormalMap, worldPosition.xz / detailScale).xyz * 2.0 - 1.0;
            detailed = normalize(vec3(t.xy + N.xz, abs(t.z) * N.y).xzy);
        }
        float detail = weights.x * above.r + weights.y * rock + weights.z * above.b;
        albedo *= mix(1.0, 2.0 * detail, fade);
        N = normalize(mix(N, detailed, fade * mix(0.35, 1.0, weights.y)));
    }
#endif
    fragColor = vec4(tessera_lightDiffuse(worldPosition, N, albedo), 1.0);
}
