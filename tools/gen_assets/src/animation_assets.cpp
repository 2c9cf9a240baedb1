// glTF files that test animation as the spec defines it (none of Khronos's samples here uses STEP or CUBICSPLINE):
// - interpolation.gltf: nine cubes, one per interpolation mode and path (as Khronos's InterpolationTest), keys at
//   uneven intervals so CUBICSPLINE's tangent scaling by the interval matters;
// - skinned_column.gltf: a column skinned to a chain of nine joints with eight influences per vertex (JOINTS_0 and
//   JOINTS_1 as unsigned shorts: Assimp 5.2 reads every set as the first one's type), the skeleton beside the mesh's node, not under it; the mesh's node
//   is moved by 3 m in x, which the spec says a skinned mesh ignores. Its "bend" animation drives the joints with
//   LINEAR, CUBICSPLINE and STEP samplers; two morph targets (a bulge, a shear) are weighted before the joints.
// - morph_wave.gltf: a 2 m square of 25 x 25 vertices with 100 morph targets (a bump each, POSITION and NORMAL, in
//   sparse accessors),
//   their weights animated by one CUBICSPLINE sampler (100 weights per key) so that many are active at once.
// - animation_pointer.gltf: KHR_animation_pointer on every kind the engine animates: an unlit quad's base colour
//   factor and its texture's KHR_texture_transform offset, a spot light's colour, intensity and outer cone, a
//   camera's yfov, and a node translation through a pointer.
// - morph_uv_color.gltf: the same unlit panel with two morph targets of the attributes Assimp does not morph:
//   TEXCOORD_0 (a texel's shift) and COLOR_0 (towards cyan), their weights animated one after the other.
#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "gltf_buffer.hpp"
#include "tessera/gen_assets/model_writers.hpp"
#include "tessera/asset/image_data.hpp"
#include "tessera/geometry/procedural.hpp"

namespace tessera::gen_assets {

namespace {

using Json = nlohmann::ordered_json;

using Packed = GltfBuffer;

// Indices, positions (with bounds) and normals of `mesh` as one primitive's attributes.
Json primitive(Packed& buffer, const asset::MeshData& mesh) {
    std::vector<float> positions, normals;
    glm::vec3 low(1e30f), high(-1e30f);
    for (const asset::Vertex& v : mesh.vertices) {
        positions.insert(positions.end(), {v.position.x, v.position.y, v.position.z});
        normals.insert(normals.end(), {v.normal.x, v.normal.y, v.normal.z});
        low = glm::min(low, v.position);
        high = glm::max(high, v.position);
    }
    const std::vector<std::uint16_t> indices(mesh.indices.begin(), mesh.indices.end());
    const int i = buffer.add(indices, "SCALAR", 5123, indices.size());
    const int p = buffer.add(positions, "VEC3", 5126, mesh.vertices.size(), {{"min", {low.x, low.y, low.z}}, {"max", {high.x, high.y, high.z}}});
    const int n = buffer.add(normals, "VEC3", 5126, mesh.vertices.size());
    return {{"attributes", {{"POSITION", p}, {"NORMAL", n}}}, {"indices", i}, {"material", 0}};
}

Json header(const char* what) {
    Json gltf;
    gltf["asset"] = {{"version", "2.0"}, {"generator", std::string("tessera_gen_assets (tools/gen_assets): ") + what}};
    gltf["scene"] = 0;
    gltf["materials"] = Json::array({{{"name", "Clay"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.55, 0.4, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.6}}}}});
    return gltf;
}

std::vector<float> quat(float degrees, glm::vec3 axis) {
    const glm::quat q = glm::angleAxis(glm::radians(degrees), glm::normalize(axis));
    return {q.x, q.y, q.z, q.w};
}

void append(std::vector<float>& to, const std::vector<float>& v) { to.insert(to.end(), v.begin(), v.end()); }

// A 2 m quad facing +Z (glTF texture coordinates, v down) as one primitive with material 0, over a 4 x 1 texture of
// grey levels 0, 255, 128, 64 sampled nearest (images, samplers and textures into `gltf`).
Json greyPanel(Packed& buffer, Json& gltf) {
    const std::vector<float> positions = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    const std::vector<float> normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    const std::vector<float> uvs = {0, 1, 1, 1, 1, 0, 0, 0};
    const std::vector<std::uint16_t> indices = {0, 1, 2, 0, 2, 3};
    Json prim = {{"attributes",
                  {{"POSITION", buffer.add(positions, "VEC3", 5126, 4, {{"min", {-1, -1, 0}}, {"max", {1, 1, 0}}})},
                   {"NORMAL", buffer.add(normals, "VEC3", 5126, 4)},
                   {"TEXCOORD_0", buffer.add(uvs, "VEC2", 5126, 4)}}},
                 {"indices", buffer.add(indices, "SCALAR", 5123, 6)},
                 {"material", 0}};
    asset::ImageData image = asset::ImageData::allocate(4, 1, 3, asset::PixelType::U8);
    const std::uint8_t levels[4] = {0, 255, 128, 64};
    for (int x = 0; x < 4; ++x)
        for (int c = 0; c < 3; ++c) image.bytes[static_cast<std::size_t>(x * 3 + c)] = levels[x];
    gltf["images"] = Json::array({{{"uri", "data:image/png;base64," + base64Encode(asset::encodePng(image))}}});
    gltf["samplers"] = Json::array({{{"magFilter", 9728}, {"minFilter", 9728}}});
    gltf["textures"] = Json::array({{{"source", 0}, {"sampler", 0}}});
    return prim;
}

}  // namespace


std::string writeInterpolationGltf() {
    Packed buffer;
    Json gltf = header("one cube per interpolation mode and animated path");
    const std::vector<float> times = {0.0f, 0.5f, 1.5f, 3.0f};
    const int input = buffer.times(times);
    // Values per path (4 keys) and tangents for CUBICSPLINE (in and out per key).
    const std::vector<std::vector<float>> translation = {{0, 0, 0}, {0, 1, 0}, {0.8f, 1, 0}, {0, 0.5f, 0.4f}};
    const std::vector<std::vector<float>> rotation = {quat(0, {0, 1, 0}), quat(90, {0, 1, 0}), quat(120, {1, 1, 0}), quat(45, {0, 0, 1})};
    const std::vector<std::vector<float>> scale = {{1, 1, 1}, {1.6f, 1, 1}, {1, 1.6f, 0.8f}, {0.5f, 0.5f, 0.5f}};
    const std::vector<float> tangent3 = {0.6f, -0.8f, 0.3f};
    const std::vector<float> tangent4 = {0.1f, -0.2f, 0.15f, 0.05f};
    Json meshes = Json::array({{{"name", "cube"}, {"primitives", Json::array({primitive(buffer, geometry::makeBox({0.3f, 0.3f, 0.3f}))})}}});
    Json nodes = Json::array(), roots = Json::array(), samplers = Json::array(), channels = Json::array();
    const char* modes[] = {"STEP", "LINEAR", "CUBICSPLINE"};
    const char* paths[] = {"translation", "rotation", "scale"};
    for (int m = 0; m < 3; ++m)
        for (int p = 0; p < 3; ++p) {
            const auto& keys = p == 0 ? translation : p == 1 ? rotation : scale;
            const std::vector<float>& tangent = p == 1 ? tangent4 : tangent3;
            std::vector<float> values;
            for (std::size_t k = 0; k < keys.size(); ++k) {
                if (m == 2) {  // in-tangent, value, out-tangent; each key's differ
                    std::vector<float> in = tangent, out = tangent;
                    for (float& x : in) x *= static_cast<float>(k) * 0.5f - 0.5f;
                    for (float& x : out) x *= 1.0f - static_cast<float>(k) * 0.3f;
                    append(values, in);
                    append(values, keys[k]);
                    append(values, out);
                } else {
                    append(values, keys[k]);
                }
            }
            const int output = buffer.add(values, p == 1 ? "VEC4" : "VEC3", 5126, keys.size() * (m == 2 ? 3 : 1));
            const int holder = static_cast<int>(nodes.size());
            nodes.push_back({{"name", std::string("slot ") + modes[m] + " " + paths[p]}, {"translation", {1.5 * p, 1.5 * m, 0.0}}, {"children", {holder + 1}}});
            nodes.push_back({{"name", std::string(modes[m]) + " " + paths[p]}, {"mesh", 0}});
            roots.push_back(holder);
            samplers.push_back({{"input", input}, {"output", output}, {"interpolation", modes[m]}});
            channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", holder + 1}, {"path", paths[p]}}}});
        }
    gltf["scenes"] = Json::array({{{"nodes", roots}}});
    gltf["nodes"] = nodes;
    gltf["meshes"] = meshes;
    // A second animation for blending tests: the LINEAR translation cube lifted 2 m over 3 s.
    const std::vector<float> lift = {0, 0, 0, 0, 2, 0};
    const int liftTimes = buffer.times({0.0f, 3.0f});
    const int liftValues = buffer.add(lift, "VEC3", 5126, 2);
    gltf["animations"] = Json::array({{{"name", "interpolation"}, {"samplers", samplers}, {"channels", channels}},
                                      {{"name", "lift"},
                                       {"samplers", Json::array({{{"input", liftTimes}, {"output", liftValues}}})},
                                       {"channels", Json::array({{{"sampler", 0}, {"target", {{"node", 7}, {"path", "translation"}}}}})}}});  // node 7: "LINEAR translation"
    buffer.finish(gltf);
    return gltf.dump(1) + "\n";
}

std::string writeSkinnedColumnGltf() {
    Packed buffer;
    Json gltf = header("a column skinned to nine joints, eight influences per vertex");
    constexpr int kJoints = 9, kRings = 33, kAround = 12;
    constexpr float kHeight = 2.0f, kRadius = 0.15f, kStep = kHeight / (kJoints - 1);
    // The column at rest: rings from y = 0 to 2, normals outwards; caps left open.
    asset::MeshData column;
    for (int r = 0; r < kRings; ++r)
        for (int a = 0; a < kAround; ++a) {
            const float angle = 6.2831853f * static_cast<float>(a) / kAround;
            asset::Vertex v;
            v.normal = {std::cos(angle), 0.0f, std::sin(angle)};
            v.position = glm::vec3(kRadius * v.normal.x, kHeight * static_cast<float>(r) / (kRings - 1), kRadius * v.normal.z);
            column.vertices.push_back(v);
        }
    for (int r = 0; r + 1 < kRings; ++r)
        for (int a = 0; a < kAround; ++a) {
            const auto i = static_cast<std::uint32_t>(r * kAround + a), j = static_cast<std::uint32_t>(r * kAround + (a + 1) % kAround);
            column.indices.insert(column.indices.end(), {i, i + kAround, j, j, i + kAround, j + kAround});
        }
    Json prim = primitive(buffer, column);
    // Eight influences: the eight joints nearest in height, weighted by a Gaussian of the distance.
    std::vector<std::uint16_t> joints0, joints1;
    std::vector<float> weights0, weights1;
    for (const asset::Vertex& v : column.vertices) {
        std::vector<std::pair<float, int>> near;
        for (int j = 0; j < kJoints; ++j) near.emplace_back(std::abs(v.position.y - kStep * static_cast<float>(j)), j);
        std::sort(near.begin(), near.end());
        near.resize(8);
        float sum = 0.0f;
        std::vector<float> w;
        for (const auto& [d, j] : near) w.push_back(std::exp(-(d / 0.35f) * (d / 0.35f)) + 1e-3f), sum += w.back();
        for (int i = 0; i < 8; ++i) {
            if (i < 4) joints0.push_back(static_cast<std::uint16_t>(near[static_cast<std::size_t>(i)].second)), weights0.push_back(w[static_cast<std::size_t>(i)] / sum);
            else joints1.push_back(static_cast<std::uint16_t>(near[static_cast<std::size_t>(i)].second)), weights1.push_back(w[static_cast<std::size_t>(i)] / sum);
        }
    }
    const std::size_t n = column.vertices.size();
    // Two morph targets, applied before the joints: a bulge around the middle and a twist-like sideways shear at the top.
    std::vector<float> bulgeP, bulgeN, shearP;
    for (const asset::Vertex& v : column.vertices) {
        const float around = std::exp(-std::pow((v.position.y - 1.0f) / 0.3f, 2.0f));
        bulgeP.insert(bulgeP.end(), {0.12f * around * v.normal.x, 0.0f, 0.12f * around * v.normal.z});
        bulgeN.insert(bulgeN.end(), {0.0f, 0.0f, 0.0f});
        const float up = v.position.y / kHeight;
        shearP.insert(shearP.end(), {0.25f * up * up, 0.0f, -0.1f * up});
    }
    const int bulge = buffer.positions(bulgeP), bulgeNormals = buffer.add(bulgeN, "VEC3", 5126, n), shear = buffer.positions(shearP);
    prim["targets"] = Json::array({{{"POSITION", bulge}, {"NORMAL", bulgeNormals}}, {{"POSITION", shear}}});
    prim["attributes"]["JOINTS_0"] = buffer.add(joints0, "VEC4", 5123, n);
    prim["attributes"]["WEIGHTS_0"] = buffer.add(weights0, "VEC4", 5126, n);
    prim["attributes"]["JOINTS_1"] = buffer.add(joints1, "VEC4", 5123, n);
    prim["attributes"]["WEIGHTS_1"] = buffer.add(weights1, "VEC4", 5126, n);
    // Nodes: 0 the mesh (moved 3 m in x, ignored for a skinned mesh), 1 the rig (0.5 m in z, a quarter turn about y),
    // 2..10 the joint chain.
    const glm::vec3 rigAt(0.0f, 0.0f, 0.5f);
    const glm::quat rigTurn = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
    Json nodes = Json::array({{{"name", "column"}, {"mesh", 0}, {"skin", 0}, {"translation", {3.0, 0.0, 0.0}}},
                              {{"name", "rig"}, {"translation", {rigAt.x, rigAt.y, rigAt.z}}, {"rotation", {rigTurn.x, rigTurn.y, rigTurn.z, rigTurn.w}}, {"children", {2}}}});
    std::vector<float> inverseBind;
    Json jointList = Json::array();
    for (int j = 0; j < kJoints; ++j) {
        Json joint = {{"name", "joint " + std::to_string(j)}, {"translation", {0.0, j == 0 ? 0.0 : kStep, 0.0}}};
        if (j + 1 < kJoints) joint["children"] = {3 + j};
        nodes.push_back(joint);
        jointList.push_back(2 + j);
        // At rest joint j sits at the rig's transform times (0, j * step, 0).
        const glm::mat4 world = glm::translate(glm::mat4(1.0f), rigAt) * glm::mat4_cast(rigTurn) *
                                glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, kStep * static_cast<float>(j), 0.0f));
        const glm::mat4 ibm = glm::inverse(world);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) inverseBind.push_back(ibm[c][r]);
    }
    gltf["scenes"] = Json::array({{{"nodes", {0, 1}}}});
    gltf["nodes"] = nodes;
    gltf["meshes"] = Json::array({{{"name", "column"}, {"primitives", Json::array({prim})}, {"weights", {0.5, 0.0}}}});
    gltf["skins"] = Json::array({{{"name", "chain"}, {"joints", jointList}, {"skeleton", 1}, {"inverseBindMatrices", buffer.add(inverseBind, "MAT4", 5126, kJoints)}}});
    // "bend": joints 1-8 turn about z and x; even joints LINEAR, odd CUBICSPLINE, the rig slides in x by STEP.
    const std::vector<float> times = {0.0f, 0.7f, 2.0f};
    const int input = buffer.times(times);
    Json samplers = Json::array(), channels = Json::array();
    for (int j = 1; j < kJoints; ++j) {
        const bool cubic = j % 2 == 1;
        std::vector<float> values;
        const float degrees[] = {0.0f, 14.0f + 2.0f * static_cast<float>(j), -9.0f};
        for (int k = 0; k < 3; ++k) {
            const std::vector<float> q = quat(degrees[k], {1.0f, 0.0f, 0.3f * static_cast<float>(j % 3)});
            if (cubic) {
                append(values, {0.02f * static_cast<float>(k), -0.03f, 0.01f, 0.0f});
                append(values, q);
                append(values, {-0.04f, 0.02f * static_cast<float>(j % 2), 0.03f, 0.01f});
            } else {
                append(values, q);
            }
        }
        samplers.push_back({{"input", input}, {"output", buffer.add(values, "VEC4", 5126, cubic ? 9 : 3)}, {"interpolation", cubic ? "CUBICSPLINE" : "LINEAR"}});
        channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", 2 + j}, {"path", "rotation"}}}});
    }
    const std::vector<float> morph = {0.5f, 0.0f, 1.0f, 0.3f, 0.0f, 1.0f};
    samplers.push_back({{"input", input}, {"output", buffer.add(morph, "SCALAR", 5126, 6)}, {"interpolation", "LINEAR"}});
    channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", 0}, {"path", "weights"}}}});
    const std::vector<float> slide = {rigAt.x, rigAt.y, rigAt.z, 0.3f, 0.0f, 0.5f, -0.2f, 0.0f, 0.5f};
    samplers.push_back({{"input", input}, {"output", buffer.add(slide, "VEC3", 5126, 3)}, {"interpolation", "STEP"}});
    channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", 1}, {"path", "translation"}}}});
    gltf["animations"] = Json::array({{{"name", "bend"}, {"samplers", samplers}, {"channels", channels}}});
    buffer.finish(gltf);
    return gltf.dump(1) + "\n";
}

std::string writeSkinnedCharacterGltf(int vertices, bool skinned) {
    Packed buffer;
    Json gltf = header(skinned ? "a benchmark figure skinned to 16 joints" : "the benchmark figure, not skinned");
    constexpr int kJoints = 16, kAround = 50;
    const int rings = std::max(2, vertices / kAround);
    const float height = 1.8f, step = height / (kJoints - 1);
    asset::MeshData body;
    for (int r = 0; r < rings; ++r)
        for (int a = 0; a < kAround; ++a) {
            const float angle = 6.2831853f * static_cast<float>(a) / kAround, y = height * static_cast<float>(r) / static_cast<float>(rings - 1);
            const float radius = 0.12f + 0.06f * std::sin(3.0f * y);
            asset::Vertex v;
            v.normal = {std::cos(angle), 0.0f, std::sin(angle)};
            v.position = {radius * v.normal.x, y, radius * v.normal.z};
            body.vertices.push_back(v);
        }
    for (int r = 0; r + 1 < rings; ++r)
        for (int a = 0; a < kAround; ++a) {
            const auto i = static_cast<std::uint32_t>(r * kAround + a), j = static_cast<std::uint32_t>(r * kAround + (a + 1) % kAround);
            body.indices.insert(body.indices.end(), {i, i + kAround, j, j, i + kAround, j + kAround});
        }
    Json prim = primitive(buffer, body);
    Json nodes = Json::array({{{"name", "figure"}, {"mesh", 0}}});
    Json jointList = Json::array();
    std::vector<float> inverseBind;
    for (int j = 0; j < kJoints; ++j) {
        Json joint = {{"name", "bone " + std::to_string(j)}, {"translation", {0.0, j == 0 ? 0.0 : step, 0.0}}};
        if (j + 1 < kJoints) joint["children"] = {2 + j};
        nodes.push_back(joint);
        jointList.push_back(1 + j);
        const glm::mat4 ibm = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -step * static_cast<float>(j), 0.0f));
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) inverseBind.push_back(ibm[c][r]);
    }
    if (skinned) {
        std::vector<std::uint16_t> joints;
        std::vector<float> weights;
        for (const asset::Vertex& v : body.vertices) {
            const float at = v.position.y / step;
            const int low = std::clamp(static_cast<int>(at), 0, kJoints - 2);
            const float f = std::clamp(at - static_cast<float>(low), 0.0f, 1.0f);
            const int prev = std::max(0, low - 1), next = std::min(kJoints - 1, low + 2);
            // Four influences: the two bones around the vertex and their neighbours.
            float w[4] = {0.15f * (1.0f - f), 0.7f * (1.0f - f) + 0.05f, 0.7f * f + 0.05f, 0.15f * f};
            const float sum = w[0] + w[1] + w[2] + w[3];
            joints.insert(joints.end(), {static_cast<std::uint16_t>(prev), static_cast<std::uint16_t>(low), static_cast<std::uint16_t>(low + 1), static_cast<std::uint16_t>(next)});
            for (float x : w) weights.push_back(x / sum);
        }
        prim["attributes"]["JOINTS_0"] = buffer.add(joints, "VEC4", 5123, body.vertices.size());
        prim["attributes"]["WEIGHTS_0"] = buffer.add(weights, "VEC4", 5126, body.vertices.size());
        nodes[0]["skin"] = 0;
        gltf["skins"] = Json::array({{{"joints", jointList}, {"inverseBindMatrices", buffer.add(inverseBind, "MAT4", 5126, kJoints)}}});
    }
    gltf["scenes"] = Json::array({{{"nodes", {0, 1}}}});
    gltf["nodes"] = nodes;
    gltf["meshes"] = Json::array({{{"name", "figure"}, {"primitives", Json::array({prim})}}});
    // Every bone sways (the same animation drives the rigid figure's bones, which move nothing there).
    const int input = buffer.times({0.0f, 0.5f, 1.0f});
    Json samplers = Json::array(), channels = Json::array();
    for (int j = 1; j < kJoints; ++j) {
        std::vector<float> values;
        for (float degrees : {-6.0f, 6.0f, -6.0f}) append(values, quat(degrees, {1.0f, 0.0f, 0.2f}));
        samplers.push_back({{"input", input}, {"output", buffer.add(values, "VEC4", 5126, 3)}});
        channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", 1 + j}, {"path", "rotation"}}}});
    }
    gltf["animations"] = Json::array({{{"name", "sway"}, {"samplers", samplers}, {"channels", channels}}});
    buffer.finish(gltf);
    return gltf.dump() + "\n";
}

std::string writeMorphWaveGltf() {
    Packed buffer;
    Json gltf = header("a square with 100 morph targets");
    constexpr int kSide = 25, kTargets = 100;
    asset::MeshData square;
    for (int z = 0; z < kSide; ++z)
        for (int x = 0; x < kSide; ++x) {
            asset::Vertex v;
            v.position = {2.0f * x / (kSide - 1) - 1.0f, 0.0f, 2.0f * z / (kSide - 1) - 1.0f};
            v.normal = {0.0f, 1.0f, 0.0f};
            square.vertices.push_back(v);
        }
    for (int z = 0; z + 1 < kSide; ++z)
        for (int x = 0; x + 1 < kSide; ++x) {
            const auto i = static_cast<std::uint32_t>(z * kSide + x);
            square.indices.insert(square.indices.end(), {i, i + kSide, i + 1, i + 1, i + kSide, i + kSide + 1});
        }
    Json prim = primitive(buffer, square);
    Json targets = Json::array();
    for (int k = 0; k < kTargets; ++k) {
        // A bump centred on a 10 x 10 grid over the square: height h(x, z) and the normal's change.
        const float cx = -0.9f + 0.2f * static_cast<float>(k % 10), cz = -0.9f + 0.2f * static_cast<float>(k / 10);
        // Sparse accessors: a bump moves only the vertices near its centre (the rest stay at the accessor's zeros).
        std::vector<std::uint16_t> moved;
        std::vector<float> dp, dn;
        for (std::size_t i = 0; i < square.vertices.size(); ++i) {
            const glm::vec3& p = square.vertices[i].position;
            const float dx = p.x - cx, dz = p.z - cz;
            if (dx * dx + dz * dz > 0.09f) continue;
            const float h = 0.15f * std::exp(-(dx * dx + dz * dz) / 0.02f);
            const glm::vec3 n = glm::normalize(glm::vec3(h * 2.0f * dx / 0.02f, 1.0f, h * 2.0f * dz / 0.02f));
            moved.push_back(static_cast<std::uint16_t>(i));
            dp.insert(dp.end(), {0.0f, h, 0.0f});
            dn.insert(dn.end(), {n.x, n.y - 1.0f, n.z});
        }
        auto sparse = [&](const std::vector<float>& values) {
            const int indices = buffer.add(moved, "SCALAR", 5123, moved.size());
            const int data = buffer.add(values, "VEC3", 5126, moved.size());
            Json accessor = {{"componentType", 5126}, {"count", square.vertices.size()}, {"type", "VEC3"},
                             {"sparse", {{"count", moved.size()}, {"indices", {{"bufferView", buffer.accessors[static_cast<std::size_t>(indices)]["bufferView"]}, {"componentType", 5123}}},
                                         {"values", {{"bufferView", buffer.accessors[static_cast<std::size_t>(data)]["bufferView"]}}}}}};
            if (&values == &dp) accessor["min"] = {0.0, 0.0, 0.0}, accessor["max"] = {0.0, 0.15, 0.0};
            buffer.accessors.push_back(accessor);
            return static_cast<int>(buffer.accessors.size() - 1);
        };
        targets.push_back({{"POSITION", sparse(dp)}, {"NORMAL", sparse(dn)}});
    }
    prim["targets"] = targets;
    const std::vector<float> times = {0.0f, 0.6f, 1.5f, 2.0f};
    const int input = buffer.times(times);
    std::vector<float> values;  // per key: 100 in-tangents, 100 weights, 100 out-tangents
    for (std::size_t key = 0; key < times.size(); ++key)
        for (int part = 0; part < 3; ++part)
            for (int k = 0; k < kTargets; ++k) {
                const float phase = static_cast<float>(k) * 0.37f + static_cast<float>(key) * 1.3f;
                values.push_back(part == 1 ? 0.5f + 0.5f * std::sin(phase) : (part == 0 ? 0.4f : -0.3f) * std::cos(phase));
            }
    gltf["scenes"] = Json::array({{{"nodes", {0}}}});
    gltf["nodes"] = Json::array({{{"name", "wave"}, {"mesh", 0}, {"translation", {0.0, 0.2, 0.0}}}});
    gltf["meshes"] = Json::array({{{"name", "wave"}, {"primitives", Json::array({prim})}}});
    gltf["animations"] = Json::array({{{"name", "ripple"},
                                       {"samplers", Json::array({{{"input", input}, {"output", buffer.add(values, "SCALAR", 5126, values.size())}, {"interpolation", "CUBICSPLINE"}}})},
                                       {"channels", Json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}})}}});
    buffer.finish(gltf);
    return gltf.dump(1) + "\n";
}

}  // namespace tessera::gen_assets

namespace tessera::gen_assets {

std::string writeAnimationPointerGltf() {
    Packed buffer;
    Json gltf = header("KHR_animation_pointer on a material, its texture transform, a light, a camera and a node");
    gltf["extensionsUsed"] = {"KHR_animation_pointer", "KHR_materials_unlit", "KHR_texture_transform", "KHR_lights_punctual"};
    Json prim = greyPanel(buffer, gltf);
    gltf["materials"] = Json::array({{{"name", "Panel"},
                                      {"pbrMetallicRoughness",
                                       {{"baseColorFactor", {1.0, 0.0, 0.0, 1.0}},
                                        {"baseColorTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"offset", {0.0, 0.0}}}}}}}}}},
                                      {"extensions", {{"KHR_materials_unlit", Json::object()}}}}});
    gltf["meshes"] = Json::array({{{"name", "panel"}, {"primitives", Json::array({prim})}}});
    gltf["extensions"] = {{"KHR_lights_punctual",
                           {{"lights", Json::array({{{"name", "spot"}, {"type", "spot"}, {"color", {1.0, 1.0, 1.0}}, {"intensity", 10.0}, {"range", 20.0},
                                                     {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.5}}}}})}}}};
    gltf["cameras"] = Json::array({{{"name", "view"}, {"type", "perspective"}, {"perspective", {{"yfov", 0.6}, {"znear", 0.1}, {"zfar", 100.0}}}}});
    // Nodes: 0 the panel, 1 the camera 4 m in front, 2 the spot light (moved by a pointer to its node's translation).
    gltf["nodes"] = Json::array({{{"name", "panel"}, {"mesh", 0}},
                                 {{"name", "camera"}, {"camera", 0}, {"translation", {0.0, 0.0, 4.0}}},
                                 {{"name", "lamp"}, {"translation", {0.0, 2.0, 2.0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}}});
    gltf["scenes"] = Json::array({{{"nodes", {0, 1, 2}}}});
    const std::vector<float> times = {0.0f, 1.0f, 2.0f};
    const int input = buffer.times(times);
    Json samplers = Json::array(), channels = Json::array();
    auto animate = [&](const std::string& pointer, const std::vector<float>& values, const char* type, const char* interpolation) {
        const std::size_t width = std::string(type) == "SCALAR" ? 1 : static_cast<std::size_t>(type[3] - '0');
        samplers.push_back({{"input", input}, {"output", buffer.add(values, type, 5126, values.size() / width)}, {"interpolation", interpolation}});
        channels.push_back({{"sampler", samplers.size() - 1},
                            {"target", {{"path", "pointer"}, {"extensions", {{"KHR_animation_pointer", {{"pointer", pointer}}}}}}}});
    };
    animate("/materials/0/pbrMetallicRoughness/baseColorFactor", {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1}, "VEC4", "LINEAR");
    animate("/materials/0/pbrMetallicRoughness/baseColorTexture/extensions/KHR_texture_transform/offset", {0, 0, 0.25f, 0, 0.5f, 0}, "VEC2", "LINEAR");
    animate("/extensions/KHR_lights_punctual/lights/0/color", {1, 1, 1, 1, 0.5f, 0, 0, 0.5f, 1}, "VEC3", "LINEAR");
    animate("/extensions/KHR_lights_punctual/lights/0/intensity", {10, 40, 5}, "SCALAR", "STEP");
    animate("/extensions/KHR_lights_punctual/lights/0/spot/outerConeAngle", {0.5f, 0.7f, 0.6f}, "SCALAR", "LINEAR");
    animate("/cameras/0/perspective/yfov", {0.6f, 0.9f, 0.7f}, "SCALAR", "LINEAR");
    animate("/nodes/2/translation", {0, 2, 2, 1, 2, 2, 1, 3, 2}, "VEC3", "LINEAR");
    gltf["animations"] = Json::array({{{"name", "pointers"}, {"samplers", samplers}, {"channels", channels}}});
    buffer.finish(gltf);
    return gltf.dump(1) + "\n";
}

std::string writeMorphUvColorGltf() {
    Packed buffer;
    Json gltf = header("morph targets of texture coordinates and vertex colours");
    gltf["extensionsUsed"] = {"KHR_materials_unlit"};
    Json prim = greyPanel(buffer, gltf);
    // White vertex colours (VEC4), and two targets: 0 moves TEXCOORD_0 by one texel in u (a quarter) and by a
    // different amount per vertex in v (which the 1-texel-high texture does not show); 1 takes COLOR_0 towards
    // cyan (VEC3: red -0.5, blue -0.25).
    prim["attributes"]["COLOR_0"] = buffer.add(std::vector<float>(16, 1.0f), "VEC4", 5126, 4);
    const std::vector<float> uvShift = {0.25f, 0.0f, 0.25f, 0.1f, 0.25f, 0.2f, 0.25f, 0.3f};
    const std::vector<float> colorShift = {-0.5f, 0.0f, -0.25f, -0.5f, 0.0f, -0.25f, -0.5f, 0.0f, -0.25f, -0.5f, 0.0f, -0.25f};
    prim["targets"] = Json::array({{{"TEXCOORD_0", buffer.add(uvShift, "VEC2", 5126, 4)}}, {{"COLOR_0", buffer.add(colorShift, "VEC3", 5126, 4)}}});
    gltf["materials"] = Json::array({{{"name", "Panel"},
                                      {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}},
                                      {"extensions", {{"KHR_materials_unlit", Json::object()}}}}});
    gltf["meshes"] = Json::array({{{"name", "panel"}, {"primitives", Json::array({prim})}, {"weights", {0.0, 0.0}}}});
    gltf["nodes"] = Json::array({{{"name", "panel"}, {"mesh", 0}}});
    gltf["scenes"] = Json::array({{{"nodes", {0}}}});
    // "shift": the texture weight 0 -> 1 over 1 s then held, the colour weight 0 -> 1 from 1 s to 2 s.
    const int input = buffer.times({0.0f, 1.0f, 2.0f});
    const int output = buffer.add(std::vector<float>{0, 0, 1, 0, 1, 1}, "SCALAR", 5126, 6);
    gltf["animations"] = Json::array({{{"name", "shift"},
                                       {"samplers", Json::array({{{"input", input}, {"output", output}, {"interpolation", "LINEAR"}}})},
                                       {"channels", Json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}})}}});
    buffer.finish(gltf);
    return gltf.dump(1) + "\n";
}

}  // namespace tessera::gen_assets

namespace tessera::gen_assets {

std::string writeNodeExtensionsGltf() {
    Packed buffer;
    Json gltf = header("EXT_mesh_gpu_instancing and KHR_node_visibility (animated through KHR_animation_pointer)");
    gltf["extensionsUsed"] = {"EXT_mesh_gpu_instancing", "KHR_node_visibility", "KHR_animation_pointer", "KHR_materials_unlit"};
    const Json box = buffer.primitive(geometry::makeBox({1.0f, 1.0f, 1.0f}));
    auto unlit = [](const char* name, Json color) {
        Json m = {{"name", name}, {"pbrMetallicRoughness", {{"baseColorFactor", std::move(color)}}}};
        m["extensions"]["KHR_materials_unlit"] = Json::object();
        return m;
    };
    gltf["materials"] = Json::array({unlit("red", {1.0, 0.0, 0.0, 1.0}), unlit("green", {0.0, 1.0, 0.0, 1.0})});
    Json red = box, green = box;
    red["material"] = 0;
    green["material"] = 1;
    gltf["meshes"] = Json::array({{{"name", "box"}, {"primitives", Json::array({red})}}, {{"name", "bulb"}, {"primitives", Json::array({green})}}});
    // Four instances of the red box along x: plain, turned 45 degrees about +Y, half size, twice as tall.
    const float s = 0.38268343f, c = 0.92387953f;  // sin and cos of 22.5 degrees
    const int translation = buffer.add(std::vector<float>{-3, 0, 0, -1, 0, 0, 1, 0, 0, 3, 0, 0}, "VEC3", 5126, 4);
    const int rotation = buffer.add(std::vector<float>{0, 0, 0, 1, 0, s, 0, c, 0, 0, 0, 1, 0, 0, 0, 1}, "VEC4", 5126, 4);
    const int scale = buffer.add(std::vector<float>{1, 1, 1, 1, 1, 1, 0.5f, 0.5f, 0.5f, 1, 2, 1}, "VEC3", 5126, 4);
    // Nodes: 0 the instanced boxes; 1 a lamp hidden at rest, over 2 its green bulb (visible itself, hidden with its parent).
    Json boxes = {{"name", "boxes"}, {"mesh", 0}};
    boxes["extensions"]["EXT_mesh_gpu_instancing"]["attributes"] = {{"TRANSLATION", translation}, {"ROTATION", rotation}, {"SCALE", scale}};
    Json lamp = {{"name", "lamp"}, {"translation", {0.0, 2.0, 0.0}}, {"children", {2}}};
    lamp["extensions"]["KHR_node_visibility"]["visible"] = false;
    Json bulb = {{"name", "bulb"}, {"mesh", 1}, {"scale", {0.5, 0.5, 0.5}}};
    bulb["extensions"]["KHR_node_visibility"]["visible"] = true;
    gltf["nodes"] = Json::array({boxes, lamp, bulb});
    gltf["scenes"] = Json::array({{{"nodes", {0, 1}}}});
    // "show" (2 s): the lamp appears at 1 s (booleans key as unsigned bytes 0 and 1, STEP).
    const int input = buffer.times({0.0f, 1.0f, 2.0f});
    const int output = buffer.add(std::vector<std::uint8_t>{0, 1, 1, 0}, "SCALAR", 5121, 3);
    Json channel = {{"sampler", 0}, {"target", {{"path", "pointer"}}}};
    channel["target"]["extensions"]["KHR_animation_pointer"]["pointer"] = "/nodes/1/extensions/KHR_node_visibility/visible";
    Json show = {{"name", "show"}, {"samplers", Json::array({{{"input", input}, {"output", output}, {"interpolation", "STEP"}}})}};
    show["channels"] = Json::array({channel});
    gltf["animations"] = Json::array({show});
    buffer.finish(gltf);
    return gltf.dump(1) + "\n";
}

}  // namespace tessera::gen_assets
