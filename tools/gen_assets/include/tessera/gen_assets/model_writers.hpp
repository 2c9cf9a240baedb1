#pragma once
// Text writers for the generated model files. Numbers go through std::to_chars, so output is independent
// of the C locale and identical on every run.
#include <cstdint>
#include <string>
#include <vector>

#include "tessera/asset/mesh_data.hpp"

namespace tessera::gen_assets {

// Wavefront OBJ with one material. OBJ's uv convention (v = 0 at the bottom of the image) is the engine's,
// so UVs are written as they are.
[[nodiscard]] std::string writeObj(const asset::MeshData& mesh, const std::string& mtlFile, const std::string& materialName);
[[nodiscard]] std::string writeMtl(const std::string& materialName, const std::string& colorTexture);
// glTF 2 with the whole buffer embedded as a base64 data: URI and one PBR material using `colorTextureUri`.
// glTF puts uv (0, 0) at the top-left of the image, so `1 - v` is written (Assimp flips it back on import).
[[nodiscard]] std::string writeGltf(const asset::MeshData& mesh, const std::string& colorTextureUri,
                                    const std::string& materialName);

// A glTF scene of a lantern: node tree, a swinging-arm animation, a point light, a camera (lantern.cpp).
[[nodiscard]] std::string writeLanternGltf();
// glTF files for the animation tests (animation_assets.cpp): one cube per interpolation mode and path; a column
// skinned to a chain of nine joints with eight influences per vertex.
[[nodiscard]] std::string writeInterpolationGltf();
[[nodiscard]] std::string writeSkinnedColumnGltf();
[[nodiscard]] std::string writeMorphWaveGltf();
// KHR_animation_pointer on a material, its texture transform, a light, a camera and a node (animation_assets.cpp).
[[nodiscard]] std::string writeAnimationPointerGltf();
// Morph targets of TEXCOORD_0 and COLOR_0 on an unlit textured panel (animation_assets.cpp).
[[nodiscard]] std::string writeMorphUvColorGltf();
// EXT_mesh_gpu_instancing and KHR_node_visibility (animation_assets.cpp).
[[nodiscard]] std::string writeNodeExtensionsGltf();
// KHR_materials_variants on one box (material_grids.cpp).
[[nodiscard]] std::string writeVariantsGltf();
// KHR_materials_sheen over a 5 x 4 grid of spheres (material_grids.cpp).
[[nodiscard]] std::string writeSheenGridGltf();
[[nodiscard]] std::string writeAnisotropyGridGltf();
[[nodiscard]] std::string writeIridescenceGridGltf();
[[nodiscard]] std::string writeDiffuseTransmissionGridGltf();
[[nodiscard]] std::string writeDispersionGridGltf();
// KHR_materials_transmission and KHR_materials_volume over a checkerboard (material_grids.cpp).
[[nodiscard]] std::string writeTransmissionGridGltf();
// KHR_materials_ior and KHR_materials_specular swept over a 5 x 4 grid of spheres (material_grids.cpp).
[[nodiscard]] std::string writeIorSpecularGridGltf();
// A benchmark figure of about `vertices` vertices skinned to a chain of 16 bones (4 influences) with a sway animation,
// or the same mesh and nodes without the skin (`skinned` false).
[[nodiscard]] std::string writeSkinnedCharacterGltf(int vertices, bool skinned);
// A large binary glTF for import benchmarks: `materials` spheres on a grid, each with its own material,
// about `triangles` triangles in all.
[[nodiscard]] std::vector<std::uint8_t> writeLargeGlb(std::size_t triangles, int materials);
[[nodiscard]] std::string base64Encode(const std::vector<std::uint8_t>& bytes);

}  // namespace tessera::gen_assets
