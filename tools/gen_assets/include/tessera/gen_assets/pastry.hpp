#pragma once
// The procedural "pastry": a croissant-like crescent whose cross-section swells in the middle, tapers to
// points at both tips and carries spiral ridges where the rolled dough overlaps.
#include "tessera/asset/mesh_data.hpp"

namespace tessera::gen_assets {

// Spiral ridges per unit of U. Shared with generatePastryColor so the browned ridges in the texture land
// on the raised ridges of the mesh.
inline constexpr float kPastryTwists = 9.0f;

struct PastryShape {
    int segments = 64;  // along the crescent (U)
    int sides = 32;     // around the cross-section (V)
};

// Triangles with outward normals (counter-clockwise from outside), UVs (u along the crescent, v around it),
// and tangents along +U. Bottom rests on y = 0, roughly 2.2 units across.
[[nodiscard]] asset::MeshData generatePastry(const PastryShape& shape = {});

}  // namespace tessera::gen_assets
