schema: effect/1
description: >
  The glTF 2.0 metallic-roughness material (shaders/include/tessera/pbr.glsl): GGX, height-correlated Smith,
  Schlick Fresnel, Lambert diffuse, multiple-scattering compensation, lit by the scene's lights and its
  environment. Parameters are named as glTF names them. Not yet: clear coat, UV transforms, vertex colours,
  alpha blending (issue #14).
stages:
  vertex: shaders/surface/lit.vert
  fragment: shaders/surface/pbr.frag
state:
  cull: back
  depth_test: less
parameters:
  baseColorFactor:   {type: vec4, default: [1.0, 1.0, 1.0, 1.0], range: [0.0, 1.0], description: "linear RGB and alpha"}
  metallicFactor:    {type: float, default: 1.0, range: [0.0, 1.0]}
  roughnessFactor:   {type: float, default: 1.0, range: [0.0, 1.0], description: "perceptual roughness (GGX alpha is its square)"}
  normalScale:       {type: float, default: 1.0, range: [0.0, 4.0]}
  occlusionStrength: {type: float, default: 1.0, range: [0.0, 1.0]}
  emissiveFactor:    {type: color, default: [0.0, 0.0, 0.0], ui: color}
  emissiveStrength:  {type: float, default: 1.0, range: [0.0, 1000.0], ui: drag, description: "KHR_materials_emissive_strength"}
  alphaCutoff:       {type: float, default: 0.5, range: [0.0, 1.0], description: "mask mode: fragments below it are discarded"}
  # Each map sits behind a switch (a compile-time define), so a material without it compiles without its fetch.
  useBaseColorTexture:         {type: bool, default: false, define: HAS_BASE_COLOR_TEXTURE, bind: model.has_base_color_map}
  useMetallicRoughnessTexture: {type: bool, default: false, define: HAS_METALLIC_ROUGHNESS_TEXTURE}
  useNormalTexture:            {type: bool, default: false, define: HAS_NORMAL_TEXTURE, bind: model.has_normal_map}
  useOcclusionTexture:         {type: bool, default: false, define: HAS_OCCLUSION_TEXTURE, bind: model.has_occlusion_map}
  useEmissiveTexture:          {type: bool, default: false, define: HAS_EMISSIVE_TEXTURE}
  baseColorTexture:         {type: texture2d, default: white, srgb: true, bind: model.base_color_map, used_when: useBaseColorTexture}
  metallicRoughnessTexture: {type: texture2d, default: white, used_when: useMetallicRoughnessTexture, description: "G roughness, B metallic"}
  normalTexture:            {type: texture2d, default: flat_normal, bind: model.normal_map, used_when: useNormalTexture}
  occlusionTexture:         {type: texture2d, default: white, bind: model.occlusion_map, used_when: useOcclusionTexture}
  emissiveTexture:          {type: texture2d, default: white, srgb: true, used_when: useEmissiveTexture}
axes:
  ALPHA_MODE: {type: enum, values: [opaque, mask], default: opaque, description: "glTF alphaMode (blend: not yet)"}
  ENERGY_COMPENSATION: {type: bool, default: true, description: "multiple-scattering compensation of the specular lobe"}
variant_budget: 16
