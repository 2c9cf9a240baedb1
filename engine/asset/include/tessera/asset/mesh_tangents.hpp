#pragma once
// Tangent frames for meshes whose file has none, as MikkTSpace defines them (Mikkelsen, "Simulation of wrinkled
// surfaces revisited", 2008; the frame glTF 2.0 says to generate and Blender, Substance and the Khronos viewer
// bake and read normal maps with): per triangle the direction of +U in the surface (from the texture coordinates'
// derivatives), projected into each corner's tangent plane and summed over the corners that share a vertex
// (position, normal and uv equal) and the triangle's uv orientation, weighted by the corner's angle. The
// bitangent is cross(normal, tangent) times the orientation's sign (+1 where +U, +V and the normal are
// right-handed), so it runs along +V (uv as Vertex::uv: v up) on both sides of a mirrored seam.
//
// Differences from the reference implementation: corners of a vertex are grouped by orientation alone (it also
// splits a vertex whose same-orientation fans do not touch), and a triangle whose texture coordinates have no
// area takes its vertices' frames from the other triangles (the reference averages its neighbours' likewise).
#include "tessera/asset/mesh_data.hpp"

namespace tessera::asset {

// Writes every vertex's tangent and bitangent from mesh.vertices' positions, normals and uv (set 0) and the
// triangles of mesh.indices. A vertex used with both orientations (a mirrored seam) is split in two; the copy
// carries its skin influences and morph target deltas. Returns the number of vertices added.
std::size_t generateTangents(MeshData& mesh);

}  // namespace tessera::asset
