// A small glTF scene that uses what the importer reads beyond meshes: a node tree (root, post, swinging arm,
// globe), two materials (metal; an emissive globe), a KHR_lights_punctual point light on the globe, a camera
// and a node TRS animation (the arm turns once about +Y in 2 s, linearly).
#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "gltf_buffer.hpp"
#include "tessera/gen_assets/model_writers.hpp"
#include "tessera/geometry/procedural.hpp"

namespace tessera::gen_assets {

namespace {

using Json = nlohmann::ordered_json;

using Buffer = GltfBuffer;

// A mesh of one primitive with `material`.
Json addMesh(Buffer& buffer, const asset::MeshData& mesh, const std::string& name, int material) {
    Json primitive = buffer.primitive(mesh);
    primitive["material"] = material;
    return {{"name", name}, {"primitives", Json::array({primitive})}};
}

}  // namespace

std::string writeLanternGltf() {
    Buffer buffer;
    Json meshes = Json::array();
    meshes.push_back(addMesh(buffer, geometry::makeBox({0.12f, 1.2f, 0.12f}), "post", 0));
    meshes.push_back(addMesh(buffer, geometry::makeBox({0.5f, 0.06f, 0.06f}), "arm", 0));
    meshes.push_back(addMesh(buffer, geometry::makeSphere(0.12f, 24, 12), "globe", 1));

    // A key every 90 degrees: glTF interpolates rotations along the shorter arc, so keys half a turn apart
    // would leave the direction to rounding.
    const float times[] = {0.0f, 0.5f, 1.0f, 1.5f, 2.0f};
    std::vector<float> rotations;
    for (float degrees : {0.0f, 90.0f, 180.0f, 270.0f, 360.0f}) {
        const glm::quat q = glm::angleAxis(glm::radians(degrees), glm::vec3(0.0f, 1.0f, 0.0f));
        rotations.insert(rotations.end(), {q.x, q.y, q.z, q.w});
    }
    const int input = buffer.add(times, sizeof times, "SCALAR", 5126, 5, {{"min", {0.0}}, {"max", {2.0}}});
    const int output = buffer.add(rotations.data(), rotations.size() * 4, "VEC4", 5126, 5);

    Json gltf;
    gltf["asset"] = {{"version", "2.0"}, {"generator", "tessera_gen_assets (tools/gen_assets)"}};
    gltf["extensionsUsed"] = {"KHR_lights_punctual", "KHR_materials_emissive_strength"};
    gltf["scene"] = 0;
    gltf["scenes"] = Json::array({{{"nodes", {0, 4}}}});
    gltf["nodes"] = Json::array({
        {{"name", "lantern"}, {"children", {1, 2}}},
        {{"name", "post"}, {"mesh", 0}, {"translation", {0.0, 0.6, 0.0}}},
        {{"name", "arm"}, {"mesh", 1}, {"translation", {0.0, 1.2, 0.0}}, {"children", {3}}},
        {{"name", "globe"}, {"mesh", 2}, {"translation", {0.4, -0.15, 0.0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}},
        {{"name", "viewer"}, {"camera", 0}, {"translation", {0.0, 1.0, 3.0}}},
    });
    gltf["meshes"] = meshes;
    gltf["materials"] = Json::array({
        {{"name", "Iron"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.25, 0.24, 0.23, 1.0}}, {"metallicFactor", 1.0}, {"roughnessFactor", 0.45}}}},
        {{"name", "Glow"},
         {"pbrMetallicRoughness", {{"baseColorFactor", {1.0, 0.9, 0.7, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.3}}},
         {"emissiveFactor", {1.0, 0.8, 0.5}},
         {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 2.0}}}}}},
    });
    gltf["cameras"] = Json::array({{{"name", "viewer"}, {"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.05}, {"zfar", 100.0}}}}});
    gltf["extensions"] = {{"KHR_lights_punctual", {{"lights", Json::array({{{"name", "globe light"}, {"type", "point"}, {"color", {1.0, 0.8, 0.55}},
                                                                             {"intensity", 2.0}, {"range", 6.0}}})}}}};
    gltf["animations"] = Json::array({{{"name", "swing"},
                                       {"samplers", Json::array({{{"input", input}, {"output", output}, {"interpolation", "LINEAR"}}})},
                                       {"channels", Json::array({{{"sampler", 0}, {"target", {{"node", 2}, {"path", "rotation"}}}}})}}});
    buffer.finish(gltf);
    return gltf.dump(1) + "\n";
}

std::vector<std::uint8_t> writeLargeGlb(std::size_t triangles, int materials) {
    Buffer buffer;
    Json meshes = Json::array(), nodes = Json::array(), mats = Json::array(), roots = Json::array();
    // One sphere per material on a square grid, each as finely divided as the triangle budget allows.
    const std::size_t perMesh = std::max<std::size_t>(triangles / static_cast<std::size_t>(std::max(1, materials)), 8);
    const int rings = std::max(2, static_cast<int>(std::sqrt(static_cast<double>(perMesh) / 4.0)));
    const int segments = std::max(3, static_cast<int>(perMesh / (2 * static_cast<std::size_t>(rings))));
    const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(materials))));
    for (int m = 0; m < materials; ++m) {
        asset::MeshData sphere = geometry::makeSphere(0.45f, segments, rings);
        // 16-bit indices in addMesh: split would be needed past 65535 vertices; keep each sphere below that.
        if (sphere.vertices.size() > 65535) sphere = geometry::makeSphere(0.45f, 255, 250);
        const float hue = static_cast<float>(m) / static_cast<float>(std::max(1, materials));
        mats.push_back({{"name", "material " + std::to_string(m)},
                        {"pbrMetallicRoughness", {{"baseColorFactor", {0.5 + 0.5 * std::cos(6.2832 * hue), 0.5 + 0.5 * std::cos(6.2832 * (hue - 0.33)),
                                                                       0.5 + 0.5 * std::cos(6.2832 * (hue - 0.67)), 1.0}},
                                                  {"metallicFactor", (m % 2) ? 1.0 : 0.0}, {"roughnessFactor", 0.2 + 0.6 * ((m * 7) % 10) / 10.0}}}});
        meshes.push_back(addMesh(buffer, sphere, "sphere " + std::to_string(m), m));
        nodes.push_back({{"name", "sphere " + std::to_string(m)}, {"mesh", m}, {"translation", {m % side, 0.0, m / side}}});
        roots.push_back(m);
    }
    Json gltf;
    gltf["asset"] = {{"version", "2.0"}, {"generator", "tessera_gen_assets --large-glb (tools/gen_assets)"}};
    gltf["scene"] = 0;
    gltf["scenes"] = Json::array({{{"nodes", roots}}});
    gltf["nodes"] = nodes;
    gltf["meshes"] = meshes;
    gltf["materials"] = mats;
    gltf["accessors"] = buffer.accessors;
    gltf["bufferViews"] = buffer.views;
    buffer.align();
    gltf["buffers"] = Json::array({{{"byteLength", buffer.bytes.size()}}});
    std::string text = gltf.dump();
    while (text.size() % 4 != 0) text += ' ';
    auto u32 = [](std::vector<std::uint8_t>& out, std::uint32_t v) {
        for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    };
    std::vector<std::uint8_t> out;
    u32(out, 0x46546C67u);  // "glTF"
    u32(out, 2);
    u32(out, static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + buffer.bytes.size()));
    u32(out, static_cast<std::uint32_t>(text.size()));
    u32(out, 0x4E4F534Au);  // "JSON"
    out.insert(out.end(), text.begin(), text.end());
    u32(out, static_cast<std::uint32_t>(buffer.bytes.size()));
    u32(out, 0x004E4942u);  // "BIN\0"
    out.insert(out.end(), buffer.bytes.begin(), buffer.bytes.end());
    return out;
}

}  // namespace tessera::gen_assets
