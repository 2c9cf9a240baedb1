#pragma once
// Procedural meshes with normals, tangents (+U) and bitangents (+V).
#include <string>

#include "tessera/asset/mesh_data.hpp"
#include "tessera/describe/scene_desc.hpp"

namespace tessera::geometry {

// Quad patches of 4 control points (counter-clockwise seen from +Y) on the XZ plane centred at the origin;
// UV 0..1 over the whole grid. Neighbouring patches share their edge vertices exactly.
// Quad patches on the XZ plane, centred on the origin. growth > 1: each cell `growth` times the size of the one
// nearer the centre (a ground or sea that reaches far with few patches; the grid stays regular, so shared edges
// stay shared and tessellation stays crack-free).
[[nodiscard]] asset::MeshData makePatchGrid(glm::vec2 size, glm::ivec2 cells, float growth = 1.0f);
[[nodiscard]] asset::MeshData makeSphere(float radius, int segments, int rings);
[[nodiscard]] asset::MeshData makeBox(glm::vec3 size);
[[nodiscard]] asset::MeshData makeCylinder(float radius, float height, int segments);
// The spec's mesh (not models: those come from asset::importModel).
[[nodiscard]] asset::MeshData makeMesh(const describe::MeshSpec& spec);
// Equal for two specs exactly when makeMesh makes the same mesh of them (objects then share one GPU mesh).
[[nodiscard]] std::string meshKey(const describe::MeshSpec& spec);

}  // namespace tessera::geometry
