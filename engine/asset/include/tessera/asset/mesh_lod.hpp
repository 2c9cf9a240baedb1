#pragma once
// Levels of detail of a triangle mesh (issue #16: thousands of objects whose triangles are smaller than a pixel):
// coarser index lists over the same vertices, made by edge collapse (meshoptimizer's meshopt_simplify, which keeps
// the seams where vertices split by normal or UV), each about half the triangles of the one before.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tessera/asset/mesh_data.hpp"

namespace tessera::asset {

struct MeshLod {
    std::vector<std::uint32_t> indices;
    // How far the simplified surface lies from the original, in the mesh's own units: the farthest vertex of the full
    // mesh from the level's triangles (measured), or meshoptimizer's estimate where that is larger. On screen:
    // error / distance * pixels per radian.
    float error = 0.0f;
};

// Larger meshes get no levels: the many-objects case is small meshes drawn many times, and the measured error
// (every vertex against every triangle of a level, pruned) grows with the square of the size.
inline constexpr std::size_t kMaxLodTriangles = 4096;

// The levels below the mesh itself, finest first: at most `maxLevels`, none with fewer than `minTriangles`
// triangles, and none when the mesh is not made of triangles, has fewer than 2 * minTriangles or more than
// kMaxLodTriangles. A level that removes less than a fifth of the one before ends the chain (the simplifier ran
// into what it must keep), as does one whose error passes a quarter of the mesh's size.
[[nodiscard]] std::vector<MeshLod> buildLods(const MeshData& mesh, int maxLevels = 5, std::size_t minTriangles = 32);

}  // namespace tessera::asset
