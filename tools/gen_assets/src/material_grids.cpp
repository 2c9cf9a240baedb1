// Test grids of glTF material extensions, as Khronos's IORTestGrid and SpecularTest: one sphere per material on a
// grid, each row sweeping one parameter, so a renderer can be compared with the Khronos Sample Viewer (and with
// itself after a change) parameter by parameter.
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "gltf_buffer.hpp"
#include "tessera/gen_assets/model_writers.hpp"
#include "tessera/asset/image_data.hpp"
#include "tessera/geometry/procedural.hpp"

namespace tessera::gen_assets {

namespace {

using Json = nlohmann::ordered_json;

// The materials laid out in rows (top first) of spheres 1 m apart in x and y, all sharing one sphere's accessors.
// `backdrop`: when true, an unlit checkerboard (10 cm cells, embedded PNG) 1 m behind the spheres, 6 x 5 m.
std::string writeSphereGrid(const std::vector<std::vector<Json>>& rows, const Json& extensionsUsed, const std::string& generator, bool backdrop = false) {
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
    if (backdrop) {
        asset::ImageData checker = asset::ImageData::allocate(64, 64, 3, asset::PixelType::U8);
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x)
                for (int k = 0; k < 3; ++k) checker.setSample(x, y, k, ((x / 32 + y / 32) % 2) ? 0.85f : (k == 2 ? 0.35f : 0.12f));
        const std::vector<std::uint8_t> png = asset::encodePng(checker);
        buffer.align();
        const std::size_t offset = buffer.bytes.size();
        buffer.bytes.insert(buffer.bytes.end(), png.begin(), png.end());
        buffer.views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", png.size()}});
        gltf["images"] = Json::array({{{"bufferView", buffer.views.size() - 1}, {"mimeType", "image/png"}}});
        gltf["samplers"] = Json::array({{{"magFilter", 9728}, {"minFilter", 9987}}});
        gltf["textures"] = Json::array({{{"source", 0}, {"sampler", 0}}});
        // A 6 x 5 m panel: uv 0..30 and 0..25 over it, so the 2 x 2-cell texture gives 10 cm cells.
        asset::MeshData panel;
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i) {
                asset::Vertex v;
                v.position = {6.0f * float(i) - 3.0f, 5.0f * float(j) - 2.5f, -1.0f};
                v.normal = {0.0f, 0.0f, 1.0f};
                v.uv = {30.0f * float(i), 25.0f * float(j)};
                panel.vertices.push_back(v);
            }
        panel.indices = {0, 1, 3, 0, 3, 2};
        Json p = buffer.primitive(panel);
        p["material"] = materials.size();
        Json board = {{"name", "checkerboard"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}};
        board["extensions"]["KHR_materials_unlit"] = Json::object();
        materials.push_back(board);
        meshes.push_back({{"name", "checkerboard"}, {"primitives", Json::array({p})}});
        nodes.push_back({{"name", "checkerboard"}, {"mesh", meshes.size() - 1}});
        roots.push_back(nodes.size() - 1);
    }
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

std::string writeVariantsGltf() {
    // KHR_materials_variants: one unlit box, red by default; the variant "green" maps it to green, "blue" to blue, and
    // "red again" maps nothing (the default stays).
    GltfBuffer buffer;
    Json primitive = buffer.primitive(geometry::makeBox({1.0f, 1.0f, 1.0f}));
    primitive["material"] = 0;
    primitive["extensions"]["KHR_materials_variants"]["mappings"] =
        Json::array({{{"material", 1}, {"variants", {0}}}, {{"material", 2}, {"variants", {1}}}});
    auto unlit = [](const char* name, Json color) {
        Json m = {{"name", name}, {"pbrMetallicRoughness", {{"baseColorFactor", std::move(color)}}}};
        m["extensions"]["KHR_materials_unlit"] = Json::object();
        return m;
    };
    Json gltf;
    gltf["asset"] = {{"version", "2.0"}, {"generator", "tessera_gen_assets (tools/gen_assets/src/material_grids.cpp)"}};
    gltf["extensionsUsed"] = {"KHR_materials_variants", "KHR_materials_unlit"};
    gltf["extensions"]["KHR_materials_variants"]["variants"] = Json::array({{{"name", "green"}}, {{"name", "blue"}}, {{"name", "red again"}}});
    gltf["scene"] = 0;
    gltf["scenes"] = Json::array({{{"nodes", {0}}}});
    gltf["nodes"] = Json::array({{{"name", "box"}, {"mesh", 0}}});
    gltf["meshes"] = Json::array({{{"name", "box"}, {"primitives", Json::array({primitive})}}});
    gltf["materials"] = Json::array({unlit("red", {1.0, 0.0, 0.0, 1.0}), unlit("green", {0.0, 1.0, 0.0, 1.0}), unlit("blue", {0.0, 0.0, 1.0, 1.0})});
    buffer.finish(gltf);
    return gltf.dump(1) + "\n";
}

std::string writeSheenGridGltf() {
    // As Khronos's SheenTestGrid: sheen roughness along the rows (0.1 .. 1), a white, a red and a blue sheen over a dark
    // blue base, and a white sheen over white.
    std::vector<std::vector<Json>> rows(4);
    const Json colors[] = {{1.0, 1.0, 1.0}, {1.0, 0.2, 0.1}, {0.2, 0.4, 1.0}, {1.0, 1.0, 1.0}};
    for (int r = 0; r < 4; ++r)
        for (double roughness : {0.1, 0.3, 0.5, 0.75, 1.0}) {
            Json m = dielectric("sheen " + std::to_string(r) + " roughness " + std::to_string(roughness).substr(0, 4),
                                r == 3 ? Json{0.8, 0.8, 0.8, 1.0} : Json{0.02, 0.03, 0.12, 1.0}, 0.7);
            m["extensions"]["KHR_materials_sheen"] = {{"sheenColorFactor", colors[r]}, {"sheenRoughnessFactor", roughness}};
            rows[static_cast<std::size_t>(r)].push_back(m);
        }
    return writeSphereGrid(rows, {"KHR_materials_sheen"}, "tessera_gen_assets (tools/gen_assets/src/material_grids.cpp)");
}

std::string writeTransmissionGridGltf() {
    std::vector<std::vector<Json>> rows(3);
    auto glass = [](const std::string& name, double transmission, double roughness) {
        Json m = dielectric(name, {1.0, 1.0, 1.0, 1.0}, roughness);
        m["extensions"]["KHR_materials_transmission"] = {{"transmissionFactor", transmission}};
        // Thin-walled, said explicitly: the same as no KHR_materials_volume in the spec, but the Khronos viewer 1.1.0
        // reads an uninitialised thickness without the extension (its MATERIAL_VOLUME is off), which refracts.
        m["extensions"]["KHR_materials_volume"] = {{"thicknessFactor", 0.0}};
        return m;
    };
    // Row 1: transmissionFactor 0 .. 1 (thin-walled, smooth); row 2: roughness 0 .. 1 (fully transmissive).
    for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) rows[0].push_back(glass("transmission " + std::to_string(t).substr(0, 4), t, 0.0));
    for (double r : {0.0, 0.25, 0.5, 0.75, 1.0}) rows[1].push_back(glass("roughness " + std::to_string(r).substr(0, 4), 1.0, r));
    // Row 3: KHR_materials_volume: solid spheres (thickness the 0.9 m diameter), tinted by attenuation, the last at ior 2.
    const Json tints[] = {{1.0, 1.0, 1.0}, {1.0, 0.55, 0.2}, {0.3, 0.9, 0.4}, {0.3, 0.5, 1.0}, {0.9, 0.9, 0.9}};
    for (int k = 0; k < 5; ++k) {
        Json m = glass("volume " + std::to_string(k), 1.0, 0.05);
        m["extensions"]["KHR_materials_volume"] = {{"thicknessFactor", 0.9}, {"attenuationDistance", 0.6}, {"attenuationColor", tints[k]}};
        if (k == 4) m["extensions"]["KHR_materials_ior"] = {{"ior", 2.0}};
        rows[2].push_back(m);
    }
    return writeSphereGrid(rows, {"KHR_materials_transmission", "KHR_materials_volume", "KHR_materials_ior", "KHR_materials_unlit"},
                           "tessera_gen_assets (tools/gen_assets/src/material_grids.cpp)", true);
}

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

std::string writeAnisotropyGridGltf() {
    // As Khronos's AnisotropyStrengthTest and AnisotropyRotationTest: strength 0 .. 1 on a rough metal, the direction
    // turned 0 .. pi at strength 0.8, and strength 0 .. 1 on a red dielectric.
    std::vector<std::vector<Json>> rows(3);
    for (double strength : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        Json m = {{"name", "metal strength " + std::to_string(strength).substr(0, 4)},
                  {"pbrMetallicRoughness", {{"baseColorFactor", {0.95, 0.93, 0.88, 1.0}}, {"metallicFactor", 1.0}, {"roughnessFactor", 0.4}}}};
        m["extensions"]["KHR_materials_anisotropy"] = {{"anisotropyStrength", strength}};
        rows[0].push_back(m);
    }
    for (int k = 0; k < 5; ++k) {
        const double rotation = 3.14159265358979 * k / 4.0;
        Json m = {{"name", "rotation " + std::to_string(k)},
                  {"pbrMetallicRoughness", {{"baseColorFactor", {0.95, 0.93, 0.88, 1.0}}, {"metallicFactor", 1.0}, {"roughnessFactor", 0.4}}}};
        m["extensions"]["KHR_materials_anisotropy"] = {{"anisotropyStrength", 0.8}, {"anisotropyRotation", rotation}};
        rows[1].push_back(m);
    }
    for (double strength : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        Json m = dielectric("dielectric strength " + std::to_string(strength).substr(0, 4), {0.6, 0.05, 0.05, 1.0}, 0.3);
        m["extensions"]["KHR_materials_anisotropy"] = {{"anisotropyStrength", strength}};
        rows[2].push_back(m);
    }
    return writeSphereGrid(rows, {"KHR_materials_anisotropy"}, "tessera_gen_assets (tools/gen_assets/src/material_grids.cpp)");
}

std::string writeIridescenceGridGltf() {
    // As Khronos's IridescenceDielectricSpheres and IridescenceMetallicSpheres: film thickness 100 .. 900 nm on a black
    // dielectric, film ior 1.2 .. 2.0 at 400 nm, iridescenceFactor 0 .. 1, and thickness on a gold metal.
    std::vector<std::vector<Json>> rows(4);
    auto film = [](Json m, double factor, double ior, double thickness) {
        m["extensions"]["KHR_materials_iridescence"] = {
            {"iridescenceFactor", factor}, {"iridescenceIor", ior}, {"iridescenceThicknessMinimum", 0.0}, {"iridescenceThicknessMaximum", thickness}};
        return m;
    };
    for (double thickness : {100.0, 300.0, 500.0, 700.0, 900.0})
        rows[0].push_back(film(dielectric("thickness " + std::to_string(int(thickness)), {0.02, 0.02, 0.02, 1.0}, 0.2), 1.0, 1.3, thickness));
    for (double ior : {1.2, 1.4, 1.6, 1.8, 2.0})
        rows[1].push_back(film(dielectric("film ior " + std::to_string(ior).substr(0, 3), {0.02, 0.02, 0.02, 1.0}, 0.2), 1.0, ior, 400.0));
    for (double factor : {0.0, 0.25, 0.5, 0.75, 1.0})
        rows[2].push_back(film(dielectric("factor " + std::to_string(factor).substr(0, 4), {0.02, 0.02, 0.02, 1.0}, 0.2), factor, 1.3, 400.0));
    for (double thickness : {100.0, 300.0, 500.0, 700.0, 900.0}) {
        Json gold = {{"name", "gold thickness " + std::to_string(int(thickness))},
                     {"pbrMetallicRoughness", {{"baseColorFactor", {1.0, 0.78, 0.34, 1.0}}, {"metallicFactor", 1.0}, {"roughnessFactor", 0.25}}}};
        rows[3].push_back(film(gold, 1.0, 1.5, thickness));
    }
    return writeSphereGrid(rows, {"KHR_materials_iridescence"}, "tessera_gen_assets (tools/gen_assets/src/material_grids.cpp)");
}

std::string writeDiffuseTransmissionGridGltf() {
    // KHR_materials_diffuse_transmission, as Khronos's DiffuseTransmissionTest: factor 0 .. 1 with a white transmission
    // colour, then coloured transmission at full factor, on a light green base (double-sided, thin).
    std::vector<std::vector<Json>> rows(2);
    auto leaf = [](const std::string& name, double factor, Json color) {
        Json m = dielectric(name, {0.3, 0.6, 0.2, 1.0}, 0.6);
        m["doubleSided"] = true;
        m["extensions"]["KHR_materials_diffuse_transmission"] = {{"diffuseTransmissionFactor", factor}, {"diffuseTransmissionColorFactor", std::move(color)}};
        return m;
    };
    for (double factor : {0.0, 0.25, 0.5, 0.75, 1.0}) rows[0].push_back(leaf("factor " + std::to_string(factor).substr(0, 4), factor, {1.0, 1.0, 1.0}));
    const Json colors[] = {{1.0, 0.2, 0.2}, {1.0, 0.8, 0.2}, {0.2, 1.0, 0.3}, {0.2, 0.4, 1.0}, {0.0, 0.0, 0.0}};
    int k = 0;
    for (const Json& c : colors) rows[1].push_back(leaf("colour " + std::to_string(k++), 1.0, c));
    return writeSphereGrid(rows, {"KHR_materials_diffuse_transmission"}, "tessera_gen_assets (tools/gen_assets/src/material_grids.cpp)");
}

std::string writeDispersionGridGltf() {
    // KHR_materials_dispersion, as Khronos's DispersionTest: solid glass spheres (thickness their 0.9 m diameter, ior 1.5)
    // in front of the checkerboard, dispersion 0 .. 10 (Abbe number infinite .. 2); a second row at ior 1.8.
    std::vector<std::vector<Json>> rows(2);
    for (double ior : {1.5, 1.8})
        for (double dispersion : {0.0, 1.0, 3.0, 6.0, 10.0}) {
            Json m = dielectric("ior " + std::to_string(ior).substr(0, 3) + " dispersion " + std::to_string(int(dispersion)), {1.0, 1.0, 1.0, 1.0}, 0.0);
            m["extensions"]["KHR_materials_transmission"] = {{"transmissionFactor", 1.0}};
            m["extensions"]["KHR_materials_volume"] = {{"thicknessFactor", 0.9}};
            m["extensions"]["KHR_materials_ior"] = {{"ior", ior}};
            m["extensions"]["KHR_materials_dispersion"] = {{"dispersion", dispersion}};
            rows[ior < 1.6 ? 0 : 1].push_back(m);
        }
    return writeSphereGrid(rows, {"KHR_materials_transmission", "KHR_materials_volume", "KHR_materials_ior", "KHR_materials_dispersion", "KHR_materials_unlit"},
                           "tessera_gen_assets (tools/gen_assets/src/material_grids.cpp)", true);
}

}  // namespace tessera::gen_assets
