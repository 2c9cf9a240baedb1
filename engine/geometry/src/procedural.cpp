#include "tessera/geometry/procedural.hpp"

#include <cmath>
#include <cstdio>

#include <glm/gtc/constants.hpp>

namespace tessera::geometry {

using namespace describe;  // the descriptions this module builds from

using asset::MeshData;
using asset::Vertex;

namespace {
// Where grid line i of n lies, as a fraction of the size from 0 to 1. With growth g > 1 each cell is g times
// the one before it, counted outwards from the centre: r(j) = s0 (g^j - 1) / (g - 1) at j cells out.
float gridLine(int i, int n, float growth) {
    if (growth <= 1.0f) return static_cast<float>(i) / static_cast<float>(n);
    const double half = 0.5 * n, j = std::abs(i - half);
    const double r = 0.5 * (std::pow(double(growth), j) - 1.0) / (std::pow(double(growth), half) - 1.0);
    return static_cast<float>(0.5 + (i < half ? -r : r));
}
}  // namespace

MeshData makePatchGrid(glm::vec2 size, glm::ivec2 cells, float growth) {
    MeshData mesh;
    mesh.name = "patch grid";
    mesh.topology = asset::Topology::Patches;
    mesh.patchVertices = 4;
    const int nx = std::max(1, cells.x), nz = std::max(1, cells.y);
    for (int z = 0; z <= nz; ++z)
        for (int x = 0; x <= nx; ++x) {
            Vertex v;
            const float u = gridLine(x, nx, growth);
            const float t = gridLine(z, nz, growth);
            v.position = {(u - 0.5f) * size.x, 0.0f, (0.5f - t) * size.y};
            v.uv = {u, t};
            v.normal = {0, 1, 0};
            v.tangent = {1, 0, 0};
            v.bitangent = {0, 0, -1};  // +V runs towards -Z
            mesh.vertices.push_back(v);
        }
    auto index = [&](int x, int z) { return static_cast<std::uint32_t>(z * (nx + 1) + x); };
    for (int z = 0; z < nz; ++z)
        for (int x = 0; x < nx; ++x) {
            // Control points in the order the tessellation stages expect: (0,0) (1,0) (1,1) (0,1) in patch UV.
            mesh.indices.insert(mesh.indices.end(), {index(x, z), index(x + 1, z), index(x + 1, z + 1), index(x, z + 1)});
        }
    return mesh;
}

MeshData makeSphere(float radius, int segments, int rings) {
    MeshData mesh;
    mesh.name = "sphere";
    segments = std::max(3, segments);
    rings = std::max(2, rings);
    const float pi = glm::pi<float>();
    for (int r = 0; r <= rings; ++r) {
        const float v = static_cast<float>(r) / static_cast<float>(rings);
        const float phi = v * pi;  // 0 at the south pole
        for (int s = 0; s <= segments; ++s) {
            const float u = static_cast<float>(s) / static_cast<float>(segments);
            const float theta = u * 2.0f * pi;
            Vertex vert;
            const glm::vec3 n{-std::cos(theta) * std::sin(phi), -std::cos(phi), std::sin(theta) * std::sin(phi)};
            vert.normal = n;
            vert.position = n * radius;
            vert.uv = {u, v};
            // d(position)/du: along the parallel; robust at the poles by construction from theta.
            vert.tangent = glm::normalize(glm::vec3{std::sin(theta), 0.0f, std::cos(theta)});
            vert.bitangent = glm::normalize(glm::cross(vert.normal, vert.tangent));
            mesh.vertices.push_back(vert);
        }
    }
    const int stride = segments + 1;
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const auto a = static_cast<std::uint32_t>(r * stride + s), b = a + 1;
            const auto c = static_cast<std::uint32_t>((r + 1) * stride + s), d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, c, b, d, c});  // counter-clockwise seen from outside
        }
    return mesh;
}

namespace {
void addQuad(MeshData& mesh, glm::vec3 center, glm::vec3 uAxis, glm::vec3 vAxis, glm::vec2 uvScale) {
    const glm::vec3 normal = glm::normalize(glm::cross(uAxis, vAxis));
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    const glm::vec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const glm::vec2& c : corners) {
        Vertex v;
        v.position = center + (c.x - 0.5f) * uAxis + (c.y - 0.5f) * vAxis;
        v.normal = normal;
        v.uv = c * uvScale;
        v.tangent = glm::normalize(uAxis);
        v.bitangent = glm::normalize(vAxis);
        mesh.vertices.push_back(v);
    }
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}
}  // namespace

MeshData makeBox(glm::vec3 size) {
    MeshData mesh;
    mesh.name = "box";
    const glm::vec3 h = size * 0.5f;
    const glm::vec3 X{size.x, 0, 0}, Y{0, size.y, 0}, Z{0, 0, size.z};
    addQuad(mesh, {0, 0, h.z}, X, Y, {size.x, size.y});    // +Z
    addQuad(mesh, {0, 0, -h.z}, -X, Y, {size.x, size.y});  // -Z
    addQuad(mesh, {h.x, 0, 0}, -Z, Y, {size.z, size.y});   // +X
    addQuad(mesh, {-h.x, 0, 0}, Z, Y, {size.z, size.y});   // -X
    addQuad(mesh, {0, h.y, 0}, X, -Z, {size.x, size.z});   // +Y
    addQuad(mesh, {0, -h.y, 0}, X, Z, {size.x, size.z});   // -Y
    return mesh;
}

MeshData makeCylinder(float radius, float height, int segments) {
    MeshData mesh;
    mesh.name = "cylinder";
    segments = std::max(3, segments);
    const float pi = glm::pi<float>();
    const float circumference = 2.0f * pi * radius;
    for (int s = 0; s <= segments; ++s) {
        const float u = static_cast<float>(s) / static_cast<float>(segments);
        const float theta = u * 2.0f * pi;
        const glm::vec3 n{std::cos(theta), 0.0f, -std::sin(theta)};
        for (int end = 0; end < 2; ++end) {
            Vertex v;
            v.position = n * radius + glm::vec3(0, (static_cast<float>(end) - 0.5f) * height, 0);
            v.normal = n;
            v.uv = {u * circumference, static_cast<float>(end) * height};
            v.tangent = {-std::sin(theta), 0.0f, -std::cos(theta)};
            v.bitangent = {0, 1, 0};
            mesh.vertices.push_back(v);
        }
    }
    for (int s = 0; s < segments; ++s) {
        const auto a = static_cast<std::uint32_t>(s * 2);
        mesh.indices.insert(mesh.indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
    }
    for (int cap = 0; cap < 2; ++cap) {
        const float y = cap == 0 ? -0.5f * height : 0.5f * height;
        const glm::vec3 n{0, cap == 0 ? -1.0f : 1.0f, 0};
        const auto center = static_cast<std::uint32_t>(mesh.vertices.size());
        Vertex c;
        c.position = {0, y, 0};
        c.normal = n;
        c.uv = {0.5f, 0.5f};
        c.tangent = {1, 0, 0};
        c.bitangent = glm::cross(n, c.tangent);
        mesh.vertices.push_back(c);
        for (int s = 0; s <= segments; ++s) {
            const float theta = static_cast<float>(s) / static_cast<float>(segments) * 2.0f * pi;
            Vertex v = c;
            v.position = {std::cos(theta) * radius, y, -std::sin(theta) * radius};
            // +V towards -Z on the top cap and +Z on the bottom one, so both caps match their tangent frame
            // (bitangent = cross(normal, tangent)) and neither shows its texture mirrored from outside.
            v.uv = {0.5f + 0.5f * std::cos(theta), 0.5f + (cap == 0 ? -0.5f : 0.5f) * std::sin(theta)};
            mesh.vertices.push_back(v);
        }
        for (int s = 0; s < segments; ++s) {
            const auto a = center + 1 + static_cast<std::uint32_t>(s);
            if (cap == 1) mesh.indices.insert(mesh.indices.end(), {center, a, a + 1});
            else mesh.indices.insert(mesh.indices.end(), {center, a + 1, a});
        }
    }
    return mesh;
}

MeshData makeMesh(const MeshSpec& spec) {
    MeshData mesh;
    switch (spec.kind) {
        case MeshKind::PatchGrid: mesh = makePatchGrid(spec.size, spec.cells, spec.growth); break;
        case MeshKind::Sphere: mesh = makeSphere(spec.radius, spec.segments, spec.rings); break;
        case MeshKind::Box: mesh = makeBox(spec.boxSize); break;
        case MeshKind::Cylinder: mesh = makeCylinder(spec.radius, spec.height, spec.segments); break;
        case MeshKind::Model: break;
    }
    if (spec.uvScale != glm::vec2(1.0f))
        for (auto& v : mesh.vertices) v.uv *= spec.uvScale;
    for (auto& v : mesh.vertices) v.uv1 = v.uv;  // one coordinate set: the second is the first
    return mesh;
}

std::string meshKey(const describe::MeshSpec& spec) {
    // Only what makeMesh reads for the kind; floats in hexadecimal so equal keys mean equal bits.
    std::string key = std::to_string(static_cast<int>(spec.kind));
    auto add = [&key](float v) {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, " %a", static_cast<double>(v));
        key += buffer;
    };
    auto addInt = [&key](int v) { key += " " + std::to_string(v); };
    switch (spec.kind) {
        case describe::MeshKind::PatchGrid: add(spec.size.x), add(spec.size.y), addInt(spec.cells.x), addInt(spec.cells.y), add(spec.growth); break;
        case describe::MeshKind::Sphere: add(spec.radius), addInt(spec.segments), addInt(spec.rings); break;
        case describe::MeshKind::Box: add(spec.boxSize.x), add(spec.boxSize.y), add(spec.boxSize.z); break;
        case describe::MeshKind::Cylinder: add(spec.radius), add(spec.height), addInt(spec.segments); break;
        case describe::MeshKind::Model: key += " " + spec.model; break;
    }
    add(spec.uvScale.x);
    add(spec.uvScale.y);
    return key;
}

}  // namespace tessera::geometry
