#include "tessera/asset/mesh_data.hpp"

namespace tessera::asset {

Bounds MeshData::bounds() const {
    // An empty mesh has zero-size bounds at the origin rather than an inverted box that would poison unions.
    if (vertices.empty()) return Bounds{};
    Bounds box{vertices.front().position, vertices.front().position};
    for (const Vertex& vertex : vertices) {
        box.min = glm::min(box.min, vertex.position);
        box.max = glm::max(box.max, vertex.position);
    }
    return box;
}

}  // namespace tessera::asset
