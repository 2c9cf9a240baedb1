schema: effect/1
description: >
  The glTF 2.0 metallic-roughness material (shaders/include/tessera/pbr.glsl): GGX, height-correlated Smith,
  Schlick Fresnel, Lambert diffuse, multiple-scattering compensation, lit by the scene's lights and its
  environment, with KHR_materials_clearcoat, KHR_materials_emissive_strength, KHR_materials_ior,
  KHR_materials_specular, KHR_materials_transmission, KHR_materials_volume, KHR_materials_dispersion,
  KHR_materials_sheen, KHR_materials_anisotropy, KHR_materials_iridescence, KHR_materials_diffuse_transmission,
  KHR_materials_unlit and KHR_texture_transform; KHR_materials_pbrSpecularGlossiness is drawn through SPECULAR
  (engine/asset/src/gltf_document.cpp converts it: f0 from the specular colour, roughness 1 - glossiness).
  Parameters are named as glTF names them. glTF's doubleSided is the material's `state: {cull: none}`;
  alphaMode blend is ALPHA_MODE blend with `state: {blend: alpha, depth_write: false}` in the transparent queue
  (data/materials/pbr/glass.material.yaml).
stages:
  vertex: shaders/surface/pbr.vert
  fragment: shaders/surface/pbr.frag
state:
  cull: back
  depth_test: less
passes:
  # Masked materials cast the shadow of what they draw: the depth passes run the alpha test (pbr_shadow.frag).
  # The layered cube pass keeps the engine's stage (its geometry stage forwards no uv): there a mask casts whole.
  shadow: {stages: {fragment: shaders/surface/pbr_shadow.frag}}
  shadow_cube_instanced: {stages: {fragment: shaders/surface/pbr_shadow_cube.frag}}
  shadow_cube_face: {stages: {fragment: shaders/surface/pbr_shadow_cube.frag}}
  # Deferred shading (a scene pass with a G-buffer): the same stage writes the surface instead of lighting it
  # (TESSERA_PASS_GBUFFER, shaders/include/tessera/gbuffer.glsl); data/effects/deferred_lighting.effect.yaml lights it.
  gbuffer: true
parameters:
  baseColorFactor:   {type: vec4, default: [1.0, 1.0, 1.0, 1.0], range: [0.0, 1.0], description: "linear RGB and alpha"}
  metallicFactor:    {type: float, default: 1.0, range: [0.0, 1.0]}
  roughnessFactor:   {type: float, default: 1.0, range: [0.0, 1.0], description: "perceptual roughness (GGX alpha is its square)"}
  normalScale:       {type: float, default: 1.0, range: [0.0, 4.0]}
  occlusionStrength: {type: float, default: 1.0, range: [0.0, 1.0]}
  emissiveFactor:    {type: color, default: [0.0, 0.0, 0.0], ui: color}
  emissiveStrength:  {type: float, default: 1.0, range: [0.0, 1000.0], ui: drag, description: "KHR_materials_emissive_strength"}
  alphaCutoff:       {type: float, default: 0.5, range: [0.0, 1.0], description: "mask mode: fragments below it are discarded"}
  clearcoatFactor:          {type: float, default: 0.0, range: [0.0, 1.0], description: "KHR_materials_clearcoat: strength of the coat (axis CLEARCOAT on)"}
  clearcoatRoughnessFactor: {type: float, default: 0.0, range: [0.0, 1.0], description: "the coat's perceptual roughness"}
  clearcoatNormalScale:     {type: float, default: 1.0, range: [0.0, 4.0]}
  ior:                 {type: float, default: 1.5, used_when: SPECULAR, range: [1.0, 5.0], description: "KHR_materials_ior: index of refraction of the dielectric (axis SPECULAR on)"}
  specularFactor:      {type: float, default: 1.0, used_when: SPECULAR, range: [0.0, 1.0], description: "KHR_materials_specular: strength of the dielectric's reflection (axis SPECULAR on)"}
  specularColorFactor: {type: color, default: [1.0, 1.0, 1.0], range: [0.0, 25.0], used_when: SPECULAR, ui: color, description: "KHR_materials_specular: tint of the dielectric's reflection at normal incidence (above 1 allowed: f0 is capped at 1)"}
  transmissionFactor:  {type: float, default: 0.0, range: [0.0, 1.0], used_when: TRANSMISSION, description: "KHR_materials_transmission: share of the diffuse light that comes through the surface (axis TRANSMISSION on; the object in the transparent queue)"}
  thicknessFactor:     {type: float, default: 0.0, range: [0.0, 100.0], ui: drag, used_when: TRANSMISSION, description: "KHR_materials_volume: thickness under the surface in the mesh's units (0: thin-walled, no refraction)"}
  attenuationDistance: {type: float, default: 0.0, range: [0.0, 1000000.0], ui: drag, used_when: TRANSMISSION, description: "KHR_materials_volume: how far light goes in the volume before it is attenuationColor (0: infinitely far)"}
  attenuationColor:    {type: color, default: [1.0, 1.0, 1.0], ui: color, used_when: TRANSMISSION, description: "KHR_materials_volume: the colour white light becomes after attenuationDistance"}
  dispersion:          {type: float, default: 0.0, range: [0.0, 20.0], ui: drag, used_when: TRANSMISSION, description: "KHR_materials_dispersion: 20 / Abbe number; the volume refracts red, green and blue at ior -/+ (ior - 1) 0.025 dispersion"}
  sheenColorFactor:     {type: color, default: [0.0, 0.0, 0.0], ui: color, used_when: SHEEN, description: "KHR_materials_sheen: colour of the sheen (axis SHEEN on)"}
  sheenRoughnessFactor: {type: float, default: 0.0, range: [0.0, 1.0], used_when: SHEEN, description: "KHR_materials_sheen: roughness of the sheen lobe"}
  anisotropyStrength: {type: float, default: 0.0, range: [0.0, 1.0], used_when: ANISOTROPY, description: "KHR_materials_anisotropy: how much the highlight stretches along the direction (axis ANISOTROPY on)"}
  anisotropyRotation: {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: ANISOTROPY, description: "KHR_materials_anisotropy: the direction, radians counter-clockwise from the tangent"}
  iridescenceFactor:           {type: float, default: 0.0, range: [0.0, 1.0], used_when: IRIDESCENCE, description: "KHR_materials_iridescence: strength of the thin film (axis IRIDESCENCE on)"}
  iridescenceIor:              {type: float, default: 1.3, range: [1.0, 3.0], used_when: IRIDESCENCE, description: "KHR_materials_iridescence: index of refraction of the film"}
  iridescenceThicknessMinimum: {type: float, default: 100.0, range: [0.0, 2000.0], ui: drag, used_when: IRIDESCENCE, description: "film thickness in nanometres where iridescenceThicknessTexture's G is 0"}
  iridescenceThicknessMaximum: {type: float, default: 400.0, range: [0.0, 2000.0], ui: drag, used_when: IRIDESCENCE, description: "film thickness in nanometres where G is 1, and without the texture"}
  diffuseTransmissionFactor:      {type: float, default: 0.0, range: [0.0, 1.0], used_when: DIFFUSE_TRANSMISSION, description: "KHR_materials_diffuse_transmission: share of the diffuse light that goes through a thin surface (axis DIFFUSE_TRANSMISSION on)"}
  diffuseTransmissionColorFactor: {type: color, default: [1.0, 1.0, 1.0], ui: color, used_when: DIFFUSE_TRANSMISSION, description: "KHR_materials_diffuse_transmission: colour of the light that comes through"}
  # Each map sits behind a switch (a compile-time define), so a material without it compiles without its fetch.
  useBaseColorTexture:         {type: bool, default: false, define: HAS_BASE_COLOR_TEXTURE, bind: model.has_base_color_map}
  useMetallicRoughnessTexture: {type: bool, default: false, define: HAS_METALLIC_ROUGHNESS_TEXTURE}
  useNormalTexture:            {type: bool, default: false, define: HAS_NORMAL_TEXTURE, bind: model.has_normal_map}
  useOcclusionTexture:         {type: bool, default: false, define: HAS_OCCLUSION_TEXTURE, bind: model.has_occlusion_map}
  useEmissiveTexture:          {type: bool, default: false, define: HAS_EMISSIVE_TEXTURE}
  useVertexColor:              {type: bool, default: false, define: HAS_VERTEX_COLOR, description: "multiply base colour by the mesh's COLOR_0"}
  useClearcoatNormalTexture:   {type: bool, default: false, define: HAS_CLEARCOAT_NORMAL_TEXTURE, description: "the coat's normal map (CLEARCOAT on)"}
  useTransmissionTexture:      {type: bool, default: false, define: HAS_TRANSMISSION_TEXTURE, description: "transmissionTexture's R scales transmissionFactor (TRANSMISSION on)"}
  useThicknessTexture:         {type: bool, default: false, define: HAS_THICKNESS_TEXTURE, description: "thicknessTexture's G scales thicknessFactor (TRANSMISSION on)"}
  useSheenColorTexture:        {type: bool, default: false, define: HAS_SHEEN_COLOR_TEXTURE, description: "sheenColorTexture's RGB scales sheenColorFactor (SHEEN on)"}
  useSheenRoughnessTexture:    {type: bool, default: false, define: HAS_SHEEN_ROUGHNESS_TEXTURE, description: "sheenRoughnessTexture's A scales sheenRoughnessFactor (SHEEN on)"}
  useSpecularTexture:          {type: bool, default: false, define: HAS_SPECULAR_TEXTURE, description: "specularTexture's alpha scales specularFactor (SPECULAR on)"}
  useSpecularColorTexture:     {type: bool, default: false, define: HAS_SPECULAR_COLOR_TEXTURE, description: "specularColorTexture's RGB scales specularColorFactor (SPECULAR on)"}
  useAnisotropyTexture:        {type: bool, default: false, define: HAS_ANISOTROPY_TEXTURE, description: "anisotropyTexture: RG direction, B strength (ANISOTROPY on)"}
  useIridescenceTexture:       {type: bool, default: false, define: HAS_IRIDESCENCE_TEXTURE, description: "iridescenceTexture's R scales iridescenceFactor (IRIDESCENCE on)"}
  useIridescenceThicknessTexture: {type: bool, default: false, define: HAS_IRIDESCENCE_THICKNESS_TEXTURE, description: "iridescenceThicknessTexture's G picks the thickness between minimum and maximum (IRIDESCENCE on)"}
  useDiffuseTransmissionTexture:      {type: bool, default: false, define: HAS_DIFFUSE_TRANSMISSION_TEXTURE, description: "diffuseTransmissionTexture's A scales diffuseTransmissionFactor (DIFFUSE_TRANSMISSION on)"}
  useDiffuseTransmissionColorTexture: {type: bool, default: false, define: HAS_DIFFUSE_TRANSMISSION_COLOR_TEXTURE, description: "diffuseTransmissionColorTexture's RGB scales its colour (DIFFUSE_TRANSMISSION on)"}
  useSpecularGlossinessTexture: {type: bool, default: false, define: HAS_SPECULAR_GLOSSINESS_TEXTURE, description: "KHR_materials_pbrSpecularGlossiness's texture: RGB scales the specular colour, A the glossiness (roughness 1 - (1 - roughnessFactor) A; SPECULAR on)"}
  baseColorTexture:         {type: texture2d, default: white, srgb: true, bind: model.base_color_map, used_when: useBaseColorTexture}
  metallicRoughnessTexture: {type: texture2d, default: white, used_when: useMetallicRoughnessTexture, description: "G roughness, B metallic"}
  normalTexture:            {type: texture2d, default: flat_normal, bind: model.normal_map, used_when: useNormalTexture}
  occlusionTexture:         {type: texture2d, default: white, bind: model.occlusion_map, used_when: useOcclusionTexture}
  emissiveTexture:          {type: texture2d, default: white, srgb: true, used_when: useEmissiveTexture}
  clearcoatTexture:          {type: texture2d, default: white, used_when: CLEARCOAT, description: "R: coat strength"}
  clearcoatRoughnessTexture: {type: texture2d, default: white, used_when: CLEARCOAT, description: "G: coat roughness"}
  clearcoatNormalTexture:    {type: texture2d, default: flat_normal, used_when: useClearcoatNormalTexture, description: "the coat's own normal map"}
  transmissionTexture:       {type: texture2d, default: white, used_when: useTransmissionTexture, description: "R: transmission"}
  thicknessTexture:          {type: texture2d, default: white, used_when: useThicknessTexture, description: "G: thickness"}
  sheenColorTexture:         {type: texture2d, default: white, srgb: true, used_when: useSheenColorTexture, description: "RGB: sheen colour"}
  sheenRoughnessTexture:     {type: texture2d, default: white, used_when: useSheenRoughnessTexture, description: "A: sheen roughness"}
  specularTexture:           {type: texture2d, default: white, used_when: useSpecularTexture, description: "A: specular strength"}
  specularColorTexture:      {type: texture2d, default: white, srgb: true, used_when: useSpecularColorTexture, description: "RGB: specular colour"}
  anisotropyTexture:          {type: texture2d, default: white, used_when: useAnisotropyTexture, description: "RG: direction in tangent space (0.5 is 0), B: strength"}
  iridescenceTexture:         {type: texture2d, default: white, used_when: useIridescenceTexture, description: "R: iridescence"}
  iridescenceThicknessTexture: {type: texture2d, default: white, used_when: useIridescenceThicknessTexture, description: "G: film thickness between minimum and maximum"}
  diffuseTransmissionTexture:      {type: texture2d, default: white, used_when: useDiffuseTransmissionTexture, description: "A: diffuse transmission"}
  diffuseTransmissionColorTexture: {type: texture2d, default: white, srgb: true, used_when: useDiffuseTransmissionColorTexture, description: "RGB: colour of the light through"}
  specularGlossinessTexture: {type: texture2d, default: white, srgb: true, used_when: useSpecularGlossinessTexture, description: "RGB: specular colour (sRGB), A: glossiness"}
  # KHR_texture_transform, per texture (shaders/include/tessera/texture_transform.glsl).
  baseColorUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: useBaseColorTexture, description: "baseColorTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  baseColorUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: useBaseColorTexture, description: "baseColorTexture: rotation in radians"}
  baseColorUvSet:       {type: int, default: 0, range: [0, 1], used_when: useBaseColorTexture, description: "baseColorTexture: texture coordinate set (glTF texCoord)"}
  metallicRoughnessUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: useMetallicRoughnessTexture, description: "metallicRoughnessTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  metallicRoughnessUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: useMetallicRoughnessTexture, description: "metallicRoughnessTexture: rotation in radians"}
  metallicRoughnessUvSet:       {type: int, default: 0, range: [0, 1], used_when: useMetallicRoughnessTexture, description: "metallicRoughnessTexture: texture coordinate set (glTF texCoord)"}
  normalUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: useNormalTexture, description: "normalTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  normalUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: useNormalTexture, description: "normalTexture: rotation in radians"}
  normalUvSet:       {type: int, default: 0, range: [0, 1], used_when: useNormalTexture, description: "normalTexture: texture coordinate set (glTF texCoord)"}
  occlusionUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: useOcclusionTexture, description: "occlusionTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  occlusionUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: useOcclusionTexture, description: "occlusionTexture: rotation in radians"}
  occlusionUvSet:       {type: int, default: 0, range: [0, 1], used_when: useOcclusionTexture, description: "occlusionTexture: texture coordinate set (glTF texCoord)"}
  emissiveUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: useEmissiveTexture, description: "emissiveTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  emissiveUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: useEmissiveTexture, description: "emissiveTexture: rotation in radians"}
  emissiveUvSet:       {type: int, default: 0, range: [0, 1], used_when: useEmissiveTexture, description: "emissiveTexture: texture coordinate set (glTF texCoord)"}
  clearcoatUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: CLEARCOAT, description: "clearcoatTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  clearcoatUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: CLEARCOAT, description: "clearcoatTexture: rotation in radians"}
  clearcoatUvSet:       {type: int, default: 0, range: [0, 1], used_when: CLEARCOAT, description: "clearcoatTexture: texture coordinate set (glTF texCoord)"}
  clearcoatRoughnessUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: CLEARCOAT, description: "clearcoatRoughnessTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  clearcoatRoughnessUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: CLEARCOAT, description: "clearcoatRoughnessTexture: rotation in radians"}
  clearcoatRoughnessUvSet:       {type: int, default: 0, range: [0, 1], used_when: CLEARCOAT, description: "clearcoatRoughnessTexture: texture coordinate set (glTF texCoord)"}
  clearcoatNormalUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: useClearcoatNormalTexture, description: "clearcoatNormalTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  clearcoatNormalUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: useClearcoatNormalTexture, description: "clearcoatNormalTexture: rotation in radians"}
  clearcoatNormalUvSet:       {type: int, default: 0, range: [0, 1], used_when: useClearcoatNormalTexture, description: "clearcoatNormalTexture: texture coordinate set (glTF texCoord)"}
  specularUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: useSpecularTexture, description: "specularTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  specularUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: useSpecularTexture, description: "specularTexture: rotation in radians"}
  specularUvSet:       {type: int, default: 0, range: [0, 1], used_when: useSpecularTexture, description: "specularTexture: texture coordinate set (glTF texCoord)"}
  specularColorUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: useSpecularColorTexture, description: "specularColorTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  specularColorUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: useSpecularColorTexture, description: "specularColorTexture: rotation in radians"}
  specularColorUvSet:       {type: int, default: 0, range: [0, 1], used_when: useSpecularColorTexture, description: "specularColorTexture: texture coordinate set (glTF texCoord)"}
  transmissionUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: useTransmissionTexture, description: "transmissionTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  transmissionUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: useTransmissionTexture, description: "transmissionTexture: rotation in radians"}
  transmissionUvSet:       {type: int, default: 0, range: [0, 1], used_when: useTransmissionTexture, description: "transmissionTexture: texture coordinate set (glTF texCoord)"}
  thicknessUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: useThicknessTexture, description: "thicknessTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  thicknessUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: useThicknessTexture, description: "thicknessTexture: rotation in radians"}
  thicknessUvSet:       {type: int, default: 0, range: [0, 1], used_when: useThicknessTexture, description: "thicknessTexture: texture coordinate set (glTF texCoord)"}
  sheenColorUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: useSheenColorTexture, description: "sheenColorTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  sheenColorUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: useSheenColorTexture, description: "sheenColorTexture: rotation in radians"}
  sheenColorUvSet:       {type: int, default: 0, range: [0, 1], used_when: useSheenColorTexture, description: "sheenColorTexture: texture coordinate set (glTF texCoord)"}
  sheenRoughnessUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: useSheenRoughnessTexture, description: "sheenRoughnessTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  sheenRoughnessUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: useSheenRoughnessTexture, description: "sheenRoughnessTexture: rotation in radians"}
  sheenRoughnessUvSet:       {type: int, default: 0, range: [0, 1], used_when: useSheenRoughnessTexture, description: "sheenRoughnessTexture: texture coordinate set (glTF texCoord)"}
  anisotropyUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: useAnisotropyTexture, description: "anisotropyTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  anisotropyUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: useAnisotropyTexture, description: "anisotropyTexture: rotation in radians"}
  anisotropyUvSet:       {type: int, default: 0, range: [0, 1], used_when: useAnisotropyTexture, description: "anisotropyTexture: texture coordinate set (glTF texCoord)"}
  iridescenceUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: useIridescenceTexture, description: "iridescenceTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  iridescenceUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: useIridescenceTexture, description: "iridescenceTexture: rotation in radians"}
  iridescenceUvSet:       {type: int, default: 0, range: [0, 1], used_when: useIridescenceTexture, description: "iridescenceTexture: texture coordinate set (glTF texCoord)"}
  iridescenceThicknessUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: useIridescenceThicknessTexture, description: "iridescenceThicknessTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  iridescenceThicknessUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: useIridescenceThicknessTexture, description: "iridescenceThicknessTexture: rotation in radians"}
  iridescenceThicknessUvSet:       {type: int, default: 0, range: [0, 1], used_when: useIridescenceThicknessTexture, description: "iridescenceThicknessTexture: texture coordinate set (glTF texCoord)"}
  diffuseTransmissionUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: useDiffuseTransmissionTexture, description: "diffuseTransmissionTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  diffuseTransmissionUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: useDiffuseTransmissionTexture, description: "diffuseTransmissionTexture: rotation in radians"}
  diffuseTransmissionUvSet:       {type: int, default: 0, range: [0, 1], used_when: useDiffuseTransmissionTexture, description: "diffuseTransmissionTexture: texture coordinate set (glTF texCoord)"}
  diffuseTransmissionColorUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: useDiffuseTransmissionColorTexture, description: "diffuseTransmissionColorTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  diffuseTransmissionColorUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: useDiffuseTransmissionColorTexture, description: "diffuseTransmissionColorTexture: rotation in radians"}
  diffuseTransmissionColorUvSet:       {type: int, default: 0, range: [0, 1], used_when: useDiffuseTransmissionColorTexture, description: "diffuseTransmissionColorTexture: texture coordinate set (glTF texCoord)"}
  specularGlossinessUvTransform: {type: vec4, default: [0.0, 0.0, 1.0, 1.0], used_when: useSpecularGlossinessTexture, description: "specularGlossinessTexture: KHR_texture_transform offset (xy) and scale (zw)"}
  specularGlossinessUvRotation:  {type: float, default: 0.0, range: [-6.2832, 6.2832], used_when: useSpecularGlossinessTexture, description: "specularGlossinessTexture: rotation in radians"}
  specularGlossinessUvSet:       {type: int, default: 0, range: [0, 1], used_when: useSpecularGlossinessTexture, description: "specularGlossinessTexture: texture coordinate set (glTF texCoord)"}
axes:
  ALPHA_MODE: {type: enum, values: [opaque, mask, blend], default: opaque, description: "glTF alphaMode"}
  CLEARCOAT: {type: bool, default: false, description: "KHR_materials_clearcoat: a second, dielectric specular layer"}
  SPECULAR: {type: bool, default: false, description: "KHR_materials_ior / KHR_materials_specular: the dielectric's reflectance from ior, specularFactor and specularColorFactor"}
  TRANSMISSION: {type: bool, default: false, description: "KHR_materials_transmission / KHR_materials_volume: light through the surface from the opaque scene behind it (draw in the transparent queue after a colour copy pass)"}
  SHEEN: {type: bool, default: false, description: "KHR_materials_sheen: a cloth-like Charlie lobe over the base"}
  ANISOTROPY: {type: bool, default: false, description: "KHR_materials_anisotropy: an anisotropic GGX lobe, stretched along a direction in the tangent plane"}
  IRIDESCENCE: {type: bool, default: false, description: "KHR_materials_iridescence: a thin film over the surface (Belcour and Barla's interference in Fourier space)"}
  DIFFUSE_TRANSMISSION: {type: bool, default: false, description: "KHR_materials_diffuse_transmission: diffuse light through thin surfaces (leaves, paper, cloth)"}
  UNLIT: {type: bool, default: false, description: "KHR_materials_unlit: the base colour as the output, no lighting"}
  ENERGY_COMPENSATION: {type: bool, default: true, description: "multiple-scattering compensation of the specular lobe"}
# Nine bool axes and a three-way one: 1536 permutations could exist; a scene compiles the few it uses.
variant_budget: 2048
