// Test grids of glTF material extensions, as Khronos's IORTestGrid and SpecularTest: one sphere per material on a
// grid, each row sweeping one parameter, so a renderer can be compared with the Khronos Sample Viewer (and with
// itself after a change) parameter by parameter.
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "gltf_buffer.hpp"
#include "tessera/gen_assets/model_writers.hpp"
#include "tessera/geometry/procedural.hpp"

namespace tessera::gen_assets {

namespace {

using Json = nlohmann::ordered_json;

// The materials laid out in rows (top first) of spheres 1 m apart in x and y, all sharing one sphere's accessors.
std::string writeSphereGrid(const std::vector<std::vector<Json>>& rows, const Json& extensionsUsed, const std::string& generator) {
    GltfBuffer buffer;
    asset::MeshData sphere = geometry::makeSphere(0.45f, 64, 32);
    // Without the poles' zero-area triangles (two corners at one position), which importers warn about.
    std::vector<std::uint32_t> kept;
    for (std::size_t t = 0; t + 2 < sphere.indices.size(); t += 3) {
        const glm::vec3 a = sphere.vertices[sphere.indices[t]].position, b = sphere.vertices[sphere.indices[t + 1]].position,
                        c = sphere.vertices[sphere.indices[t + 2]].position;
        if (a != b && b != c && a != c) kept.insert(kept.end(), {sphere.indices[t], sphere.indices[t + 1], sphere.indices[t + 2]});
    }
    sphere.indices = kept;
    const Json primitive = buffer.primitive(sphere);
    Json meshes = Json::array(), nodes = Json::array(), materials = Json::array(), roots = Json::array();
    for (std::size_t r = 0; r < rows.size(); ++r)
        for (std::size_t c = 0; c < rows[r].size(); ++c) {
            const int index = static_cast<int>(materials.size());
            materials.push_back(rows[r][c]);
            Json p = primitive;
            p["material"] = index;
            meshes.push_back({{"name", rows[r][c]["name"]}, {"primitives", Json::array({p})}});
            const double x = static_cast<double>(c) - 0.5 * static_cast<double>(rows[r].size() - 1);
            const double y = 0.5 * static_cast<double>(rows.size() - 1) - static_cast<double>(r);
            nodes.push_back({{"name", rows[r][c]["name"]}, {"mesh", index}, {"translation", {x, y, 0.0}}});
            roots.push_back(index);
        }
    Json gltf;
    gltf["asset"] = {{"version", "2.0"}, {"generator", generator}};
    gltf["extensionsUsed"] = extensionsUsed;
    gltf["scene"] = 0;
    gltf["scenes"] = Json::array({{{"nodes", roots}}});
    gltf["nodes"] = nodes;
    gltf["meshes"] = meshes;
    gltf["materials"] = materials;
    buffer.finish(gltf);
    return gltf.dump(1) + "\n";
}

Json dielectric(const std::string& name, Json base, double roughness) {
    return {{"name", name}, {"pbrMetallicRoughness", {{"baseColorFactor", std::move(base)}, {"metallicFactor", 0.0}, {"roughnessFactor", roughness}}}};
}

}  // namespace

std::string writeIorSpecularGridGltf() {
    const Json blue = {0.05, 0.08, 0.3, 1.0};
    std::vector<std::vector<Json>> rows(4);
    // Rows 1-2: ior 1 .. 3 on a dark blue dielectric, smooth then rough (KHR_materials_ior).
    for (double roughness : {0.1, 0.5})
        for (double ior : {1.0, 1.25, 1.5, 2.0, 3.0}) {
            Json m = dielectric("ior " + std::to_string(ior).substr(0, 4) + " roughness " + std::to_string(roughness).substr(0, 3), blue, roughness);
            m["extensions"]["KHR_materials_ior"] = {{"ior", ior}};
            rows[roughness < 0.3 ? 0 : 1].push_back(m);
        }
    // Row 3: specularFactor 0 .. 1 at the default ior (KHR_materials_specular).
    for (double weight : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        Json m = dielectric("specular " + std::to_string(weight).substr(0, 4), blue, 0.2);
        m["extensions"]["KHR_materials_specular"] = {{"specularFactor", weight}};
        rows[2].push_back(m);
    }
    // Row 4: specularColorFactor tints at ior 2, a grey base (both extensions; the last tint past 1 is clamped).
    const Json tints[] = {{1.0, 0.1, 0.1}, {0.1, 1.0, 0.1}, {0.1, 0.1, 1.0}, {1.0, 0.8, 0.3}, {1.0, 1.0, 1.0}};
    int k = 0;
    for (const Json& tint : tints) {
        Json m = dielectric("specular colour " + std::to_string(k++), {0.2, 0.2, 0.2, 1.0}, 0.2);
        m["extensions"]["KHR_materials_ior"] = {{"ior", 2.0}};
        m["extensions"]["KHR_materials_specular"] = {{"specularColorFactor", tint}};
        rows[3].push_back(m);
    }
    return writeSphereGrid(rows, {"KHR_materials_ior", "KHR_materials_specular"}, "tessera_gen_assets (tools/gen_assets/src/material_grids.cpp)");
}

}  // namespace tessera::gen_assets
