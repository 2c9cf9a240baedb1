#include "tessera/gen_assets/pastry.hpp"

#include <algorithm>
#include <cmath>

namespace tessera::gen_assets {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kArc = 200.0f * kPi / 180.0f;  // how far the crescent bends
constexpr float kSpineRadius = 0.75f;
constexpr float kMaxRadius = 0.42f;  // cross-section radius at the middle

glm::vec3 surface(float s, float phi) {
    const float theta = (s - 0.5f) * kArc;
    const glm::vec3 spine(kSpineRadius * std::sin(theta), 0.0f, -kSpineRadius * std::cos(theta));
    const glm::vec3 forward(std::cos(theta), 0.0f, std::sin(theta));
    const glm::vec3 up(0.0f, 1.0f, 0.0f);
    const glm::vec3 side = glm::cross(forward, up);
    // pow < 1 keeps the body plump and pinches only near the tips; the radius is exactly 0 at both ends.
    const float radius = kMaxRadius * std::pow(std::max(std::sin(kPi * s), 0.0f), 0.75f);
    const float ridge = 0.5f + 0.5f * std::cos(2.0f * kPi * (s * kPastryTwists + phi / (2.0f * kPi)));
    const float r = radius * (0.9f + 0.14f * ridge);
    float y = 0.8f * std::sin(phi);
    if (y < 0.0f) y *= 0.55f;  // flatter underside: it was baked on a tray
    return spine + r * (std::cos(phi) * side + y * up);
}

}  // namespace

asset::MeshData generatePastry(const PastryShape& shape) {
    const int segments = std::max(shape.segments, 2);
    const int sides = std::max(shape.sides, 3);
    const int columns = sides + 1;  // the seam column repeats the first with v = 1
    asset::MeshData mesh;
    mesh.name = "pastry";
    mesh.vertices.resize(static_cast<std::size_t>((segments + 1) * columns));
    const auto index = [&](int i, int j) { return static_cast<std::uint32_t>(i * columns + j); };

    for (int i = 0; i <= segments; ++i)
        for (int j = 0; j <= sides; ++j) {
            const float s = static_cast<float>(i) / static_cast<float>(segments);
            const float v = static_cast<float>(j) / static_cast<float>(sides);
            asset::Vertex& vertex = mesh.vertices[index(i, j)];
            vertex.position = surface(s, v * 2.0f * kPi);
            vertex.uv = {s, v};
            vertex.normal = glm::vec3(0.0f);
        }

    // At the tips a whole ring collapses to one point; the triangle with two corners there is skipped.
    for (int i = 0; i < segments; ++i)
        for (int j = 0; j < sides; ++j) {
            const std::uint32_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
            if (i != segments - 1) mesh.indices.insert(mesh.indices.end(), {a, b, c});
            if (i != 0) mesh.indices.insert(mesh.indices.end(), {a, c, d});
        }

    // Area-weighted face normals, then shared across the seam and the collapsed tip rings so they are smooth.
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        asset::Vertex& p0 = mesh.vertices[mesh.indices[t]];
        asset::Vertex& p1 = mesh.vertices[mesh.indices[t + 1]];
        asset::Vertex& p2 = mesh.vertices[mesh.indices[t + 2]];
        const glm::vec3 n = glm::cross(p1.position - p0.position, p2.position - p0.position);
        p0.normal += n;
        p1.normal += n;
        p2.normal += n;
    }
    for (int i = 0; i <= segments; ++i) {
        const bool tip = i == 0 || i == segments;
        glm::vec3 ring(0.0f);
        for (int j = 0; j < sides; ++j) ring += mesh.vertices[index(i, j)].normal;
        const glm::vec3 seam = mesh.vertices[index(i, 0)].normal + mesh.vertices[index(i, sides)].normal;
        for (int j = 0; j <= sides; ++j) {
            glm::vec3& n = mesh.vertices[index(i, j)].normal;
            if (tip) n = ring;
            else if (j == 0 || j == sides) n = seam;
            n = glm::normalize(n);
        }
    }

    // Tangent along +U from the surface's own derivative (central difference), made orthogonal to the normal.
    for (int i = 0; i <= segments; ++i)
        for (int j = 0; j <= sides; ++j) {
            asset::Vertex& vertex = mesh.vertices[index(i, j)];
            const float s = vertex.uv.x;
            const float phi = vertex.uv.y * 2.0f * kPi;
            constexpr float kStep = 1e-3f;
            glm::vec3 along = surface(std::min(s + kStep, 1.0f), phi) - surface(std::max(s - kStep, 0.0f), phi);
            along -= vertex.normal * glm::dot(vertex.normal, along);
            vertex.tangent = glm::normalize(along);
            vertex.bitangent = glm::cross(vertex.normal, vertex.tangent);
        }

    // Rest the flat underside on y = 0.
    float lowest = mesh.vertices.front().position.y;
    for (const asset::Vertex& vertex : mesh.vertices) lowest = std::min(lowest, vertex.position.y);
    for (asset::Vertex& vertex : mesh.vertices) vertex.position.y -= lowest;
    return mesh;
}

}  // namespace tessera::gen_assets
