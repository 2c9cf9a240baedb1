schema: effect/1
description: >
  The seed's material: diffuse and specular colour, specular power, smoothness, Blinn-Phong blended with
  Heidrich-Seidel anisotropy; colour, normal, AO and roughness maps; metallic and clear coat beyond the seed.
stages:
  vertex: shaders/surface/lit.vert
  fragment: shaders/surface/lit.frag
state:
  cull: back
  depth_test: less
parameters:  # `bind: model.*`: a model file's own maps (an .mtl's map_Kd, ...) fill these for its meshes
  diffuseColor:   {type: color, default: [0.8, 0.8, 0.8], ui: color}
  specularColor:  {type: color, default: [1.0, 1.0, 1.0], ui: color}
  specularPower:  {type: float, default: 32.0, range: [1.0, 512.0], ui: drag, description: "sharpness of the highlight"}
  smoothness:     {type: float, default: 0.5, range: [0.0, 1.0], ignored_when: useRoughnessMap, description: "how much specular is added: 0 matte, 1 shiny"}
  anisotropy:     {type: float, default: 0.0, range: [0.0, 1.0], description: "0 Blinn-Phong, 1 Heidrich-Seidel"}
  metallic:       {type: float, default: 0.0, range: [0.0, 1.0]}
  clearcoat:      {type: float, default: 0.0, range: [0.0, 1.0]}
  clearcoatPower: {type: float, default: 256.0, range: [8.0, 2048.0], ui: drag}
  uvScale:        {type: float, default: 1.0, range: [0.01, 64.0], ui: drag}
  normalStrength: {type: float, default: 1.0, range: [0.0, 4.0]}
  emissive:       {type: float, default: 0.0, range: [0.0, 100.0], ui: drag}
  useColorMap:    {type: bool, default: false, bind: model.has_base_color_map}
  useNormalMap:   {type: bool, default: false, bind: model.has_normal_map}
  useAoMap:       {type: bool, default: false, bind: model.has_occlusion_map}
  useRoughnessMap: {type: bool, default: false, bind: model.has_roughness_map}
  colorMap:       {type: texture2d, default: white, srgb: true, bind: model.base_color_map}
  normalMap:      {type: texture2d, default: flat_normal, bind: model.normal_map}
  aoMap:          {type: texture2d, default: white, bind: model.occlusion_map}
  roughnessMap:   {type: texture2d, default: black, bind: model.roughness_map}
axes:
  DEBUG_VIEW: {type: enum, values: [shaded, normal, uv], default: shaded, description: "what the fragment writes: the lit colour, the normal or the UV"}
variant_budget: 4
# Rendered headless by the GL tests for every permutation of the axes (tests/gl/descriptor_tests_test.cpp),
# compared with tests/golden/descriptors/lit.<test>.<permutation>.png.
tests:
  - name: sphere
    mesh: {type: sphere, radius: 1.0, segments: 32, rings: 16}
    camera: {position: [0.0, 0.6, 3.2], target: [0.0, 0.0, 0.0], fov: 45}
    parameters: {diffuseColor: [0.85, 0.35, 0.2], specularPower: 48.0, smoothness: 0.6}
    size: [64, 64]
    tolerance: 3
  - name: brick_box
    mesh: {type: box, size: [1.4, 1.4, 1.4]}
    camera: {position: [2.2, 1.8, 2.6], target: [0.0, 0.0, 0.0], fov: 45}
    parameters:
      uvScale: 1.0
      useColorMap: true
      useNormalMap: true
      colorMap: data/textures/brick_color.png
      normalMap: data/textures/brick_normal.png
    size: [64, 64]
