schema: material/1
description: >
  The seed's brick (data/materials/brick.material.yaml) as a PBR material, with the same maps: colour, normal,
  ambient occlusion and roughness (the roughness map read as glTF's metallic-roughness texture; not metallic).
  The benchmarks compare the two per pixel.
effect: data/effects/pbr.effect.yaml
parameters:
  metallicFactor: 0.0
  roughnessFactor: 1.0
  useBaseColorTexture: true
  baseColorTexture: data/textures/brick_color.png
  useNormalTexture: true
  normalTexture: data/textures/brick_normal.png
  useOcclusionTexture: true
  occlusionTexture: data/textures/brick_ao.png
  useMetallicRoughnessTexture: true
  metallicRoughnessTexture: data/textures/brick_roughness.png
