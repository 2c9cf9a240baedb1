// Hostile model files: each must give a failure naming the file and the reason, never a crash or a hang
// (run these under TESSERA_SANITIZE too).
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tessera/asset/image_data.hpp"
#include "tessera/asset/model_import.hpp"
#include "tessera/gen_assets/model_writers.hpp"
#include "test_files.hpp"

namespace tessera::asset {
namespace {

using Json = nlohmann::json;
using test::freshTempFolder;
using test::writeFile;

void expectFailure(const std::string& path, const std::string& reason, const ModelImportLimits& limits = {}) {
    const Result<ModelData> result = importModel(path, limits);
    ASSERT_FALSE(result.ok()) << path << " was accepted";
    // "path: error: ..." or, where the line is known, "path:line: error: ...".
    ASSERT_FALSE(result.diagnostics().empty());
    const Diagnostic& first = result.diagnostics().items().front();
    EXPECT_EQ(first.severity, Severity::Error);
    EXPECT_EQ(first.pos.file, path);
    EXPECT_TRUE(result.diagnostics().contains(path)) << result.diagnostics().str();
    EXPECT_GT(first.message.size(), 10u) << "a reason";
    EXPECT_TRUE(result.diagnostics().contains(reason)) << "expected '" << reason << "' in:\n" << result.diagnostics().str();
}

// Deterministic pseudo-random bytes (a linear congruential generator; the values only need to look random).
std::string garbage(std::size_t size, std::uint32_t seed) {
    std::string bytes(size, '\0');
    for (char& c : bytes) {
        seed = seed * 1664525u + 1013904223u;
        c = static_cast<char>(seed >> 24);
    }
    return bytes;
}

// A valid one-triangle glTF: three float positions and three u16 indices in one 44-byte buffer.
std::vector<std::uint8_t> triangleBuffer(std::uint16_t lastIndex = 2) {
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const std::uint16_t indices[4] = {0, 1, lastIndex, 0};
    std::vector<std::uint8_t> bytes(44);
    std::memcpy(bytes.data(), positions, 36);
    std::memcpy(bytes.data() + 36, indices, 8);
    return bytes;
}

Json triangleGltf(const std::vector<std::uint8_t>& buffer = triangleBuffer()) {
    return Json::parse(R"({
      "asset": {"version": "2.0"},
      "scene": 0, "scenes": [{"nodes": [0]}],
      "nodes": [{"mesh": 0}],
      "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
      "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
        {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
      "buffers": [{"byteLength": 44}]
    })")
        .patch(Json::array({{{"op", "add"}, {"path", "/buffers/0/uri"},
                             {"value", "data:application/octet-stream;base64," + gen_assets::base64Encode(buffer)}}}));
}

std::string writeGltf(const std::string& name, const Json& document) {
    return writeFile(freshTempFolder() / name, document.dump());
}

void appendU32(std::string& out, std::uint32_t value) {
    for (int shift = 0; shift < 32; shift += 8) out += static_cast<char>(value >> shift);
}

// The triangle as a .glb: JSON chunk plus BIN chunk. `jsonRemainder` 0 pads the JSON chunk as the format says;
// 1-3 leave it that many bytes past a multiple of 4 (the binary chunk straight after it).
std::string triangleGlb(std::size_t jsonRemainder = 0) {
    Json document = triangleGltf();
    document["buffers"][0].erase("uri");
    std::string json = document.dump();
    while (json.size() % 4 != jsonRemainder) json += ' ';
    const std::vector<std::uint8_t> bin = triangleBuffer();
    std::string out = "glTF";
    appendU32(out, 2);
    appendU32(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
    appendU32(out, static_cast<std::uint32_t>(json.size()));
    out += "JSON";
    out += json;
    appendU32(out, static_cast<std::uint32_t>(bin.size()));
    out += std::string("BIN\0", 4);
    out.append(bin.begin(), bin.end());
    return out;
}

TEST(HostileModel, ValidTriangleBaselinesImport) {
    // The hostile glTF cases below are each one edit away from these files, which must import.
    const Result<ModelData> gltf = importModel(writeGltf("triangle.gltf", triangleGltf()));
    ASSERT_TRUE(gltf.ok()) << gltf.diagnostics().str();
    EXPECT_EQ(gltf->meshes.front().indices.size(), 3u);
    const Result<ModelData> glb = importModel(writeFile(freshTempFolder() / "triangle.glb", triangleGlb()));
    ASSERT_TRUE(glb.ok()) << glb.diagnostics().str();
}

// Issue #39 case 17: lights and cameras outside glTF's ranges were clamped without a word (a negative intensity or
// colour turned a light off, 1e30 gave a white frame, yfov 0 or ymag 0 a one-colour frame). Each is now a warning
// naming the list entry and key, at the list's position; what the engine uses is still a safe value.
TEST(HostileModel, GltfLightsAndCamerasOutsideTheirRangesAreWarnedAbout) {
    Json document = triangleGltf();
    document["extensionsUsed"] = {"KHR_lights_punctual"};
    document["extensions"]["KHR_lights_punctual"]["lights"] = Json::parse(R"([
        {"type": "point", "intensity": -2},
        {"type": "point", "intensity": 1e30},
        {"type": "directional", "color": [-1, 0.5, 2]},
        {"type": "spot", "spot": {"innerConeAngle": 0.5, "outerConeAngle": 0.5}},
        {"type": "spot", "spot": {"outerConeAngle": 3.0}},
        {"type": "point", "range": 0},
        {"type": "point", "intensity": 5, "color": [1, 0.5, 0.25], "range": 10}])");
    document["cameras"] = Json::parse(R"([
        {"type": "perspective", "perspective": {"yfov": 0, "znear": 0.1}},
        {"type": "perspective", "perspective": {"yfov": -1, "znear": 0.1}},
        {"type": "orthographic", "orthographic": {"xmag": 1, "ymag": 0, "znear": 0, "zfar": 10}},
        {"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 100}}])");
    // Each light and camera on a node of its own (the importer keeps those the scene places).
    for (int i = 0; i < 7; ++i) {
        document["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", i}}}}}});
        document["scenes"][0]["nodes"].push_back(document["nodes"].size() - 1);
    }
    for (int i = 0; i < 4; ++i) {
        document["nodes"].push_back({{"camera", i}});
        document["scenes"][0]["nodes"].push_back(document["nodes"].size() - 1);
    }
    const std::string path = writeGltf("ranges.gltf", document);
    const Result<ModelData> model = importModel(path);
    ASSERT_TRUE(model) << model.diagnostics().str();
    const Diagnostics& d = model.diagnostics();
    for (const char* expected : {"KHR_lights_punctual.lights[0].intensity is -2; glTF allows intensity >= 0, so the light gives no light",
                                 "KHR_lights_punctual.lights[1].intensity is 1e+30",
                                 "KHR_lights_punctual.lights[2].color is -1; glTF allows components in [0, 1], so each is clamped into it (the light is [0, 0.5, 1])",
                                 "KHR_lights_punctual.lights[3].spot.innerConeAngle is 0.5; glTF allows 0 <= innerConeAngle < outerConeAngle",
                                 "KHR_lights_punctual.lights[4].spot.outerConeAngle is 3; glTF allows 0 < outerConeAngle <= pi/2",
                                 "KHR_lights_punctual.lights[5].range is 0; glTF allows range > 0, so the range is infinite",
                                 "cameras[0].yfov is 0; glTF allows 0 < yfov < pi", "cameras[1].yfov is -1",
                                 "cameras[2].ymag is 0; glTF allows any value but 0"})
        EXPECT_TRUE(d.contains(expected)) << "expected '" << expected << "' in:\n" << d.str();
    EXPECT_FALSE(d.contains("lights[6]")) << "a light within range is not mentioned:\n" << d.str();
    EXPECT_FALSE(d.contains("cameras[3]")) << d.str();
    EXPECT_FALSE(d.contains("cameras[2].znear")) << "an orthographic znear of 0 is allowed:\n" << d.str();
    for (const Diagnostic& item : d.items())
        if (item.message.find("glTF allows") != std::string::npos) {
            EXPECT_EQ(item.severity, Severity::Warning);
            EXPECT_EQ(item.pos.file, path);
            EXPECT_GT(item.pos.line, 0) << item.str();
        }
    // What the engine uses stays safe: no light brighter than its limit, no cone wider than a half turn.
    ASSERT_EQ(model->lights.size(), 7u);
    EXPECT_EQ(model->lights[0].intensity, 0.0f);
    EXPECT_EQ(model->lights[1].intensity, 1e9f);
    EXPECT_EQ(model->lights[2].color, glm::vec3(0.0f, 0.5f, 1.0f));
    EXPECT_LE(model->lights[4].outerCone, 1.5707964f);
    ASSERT_EQ(model->cameras.size(), 4u);
    EXPECT_GT(model->cameras[0].yfov, 0.0f);
    EXPECT_GT(model->cameras[2].ymag, 0.0f);
}

// Issue #39 case 22 (part): a far plane before the near one reached the user as Assimp's "aiCamera::mClipPlaneFar
// must be >= aiCamera::mClipPlaneNear"; the preflight now says which camera and what glTF requires.
TEST(HostileModel, GltfCameraFarPlaneBeforeItsNearPlane) {
    Json document = triangleGltf();
    document["cameras"] = Json::parse(R"([{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 1, "zfar": 0.5}}])");
    document["nodes"].push_back({{"camera", 0}});
    document["scenes"][0]["nodes"].push_back(1);
    expectFailure(writeGltf("far_before_near.gltf", document), "glTF camera 0 (perspective): zfar 0.5 is not greater than znear 1 (glTF requires zfar > znear)");
    // The same for a spot light's cones ("aiLight::mAngleInnerCone is larger than aiLight::mAngleOuterCone").
    Json spot = triangleGltf();
    spot["extensionsUsed"] = {"KHR_lights_punctual"};
    spot["extensions"]["KHR_lights_punctual"]["lights"] = Json::parse(R"([{"type": "spot", "spot": {"innerConeAngle": 1.0, "outerConeAngle": 0.5}}])");
    spot["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    spot["scenes"][0]["nodes"].push_back(1);
    expectFailure(writeGltf("inner_wider.gltf", spot), "glTF KHR_lights_punctual light 0: innerConeAngle 1 is larger than outerConeAngle 0.5");
}

// Issue #39 case 13: NaN, infinite or huge animation values were imported and made the object vanish at those times
// (the same 1e30 as a static scale is refused). A key of the triangle's node translated to `second`.
Json animatedTriangle(const float second[3], const char* path = "translation", std::array<float, 2> keyTimes = {0.0f, 1.0f}) {
    std::vector<std::uint8_t> bytes = triangleBuffer();
    const float times[2] = {keyTimes[0], keyTimes[1]};
    const float values[6] = {0.0f, 0.0f, 0.0f, second[0], second[1], second[2]};
    const bool rotation = std::string(path) == "rotation";
    const float quats[8] = {0, 0, 0, 1, second[0], second[1], second[2], 0};
    bytes.resize(44 + 8 + (rotation ? 32 : 24));
    std::memcpy(bytes.data() + 44, times, 8);
    if (rotation) std::memcpy(bytes.data() + 52, quats, 32);
    else std::memcpy(bytes.data() + 52, values, 24);
    Json document = triangleGltf(bytes);
    document["buffers"][0]["byteLength"] = bytes.size();
    document["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 44}, {"byteLength", 8}});
    document["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 52}, {"byteLength", rotation ? 32 : 24}});
    document["accessors"].push_back({{"bufferView", 2}, {"componentType", 5126}, {"count", 2}, {"type", "SCALAR"}, {"min", {0.0}}, {"max", {1.0}}});
    document["accessors"].push_back({{"bufferView", 3}, {"componentType", 5126}, {"count", 2}, {"type", rotation ? "VEC4" : "VEC3"}});
    document["animations"] = Json::parse(R"([{"name": "move", "channels": [{"sampler": 0, "target": {"node": 0, "path": ""}}],
                                               "samplers": [{"input": 2, "output": 3}]}])");
    document["animations"][0]["channels"][0]["target"]["path"] = path;
    return document;
}

TEST(HostileModel, GltfAnimationValuesThatWouldHideTheNodeAreErrors) {
    const float fine[3] = {1.0f, 0.0f, 0.0f};
    const Result<ModelData> ok = importModel(writeGltf("moving.gltf", animatedTriangle(fine)));
    ASSERT_TRUE(ok) << ok.diagnostics().str();
    ASSERT_EQ(ok->animations.size(), 1u) << "the baseline animates";
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const float notFinite[3] = {nan, 0.0f, 0.0f}, infinite[3] = {0.0f, inf, 0.0f}, huge[3] = {1e30f, 0.0f, 0.0f}, zero[3] = {0.0f, 0.0f, 0.0f};
    expectFailure(writeGltf("nan_key.gltf", animatedTriangle(notFinite)), "translation key 1 is not finite (NaN or infinity)");
    expectFailure(writeGltf("inf_key.gltf", animatedTriangle(infinite)), "translation key 1 is not finite (NaN or infinity)");
    expectFailure(writeGltf("huge_key.gltf", animatedTriangle(huge)), "translation key 1 moves the node beyond the coordinate limit of 1e12");
    expectFailure(writeGltf("huge_scale.gltf", animatedTriangle(huge, "scale")), "scale key 1 scales the node by more than a million");
    expectFailure(writeGltf("zero_rotation.gltf", animatedTriangle(zero, "rotation")), "rotation key 1 is a rotation of zero length");
}

// Issue #39 case 19 (part): accepted without a word before: a node rotation of zero length (Assimp made it a
// rotation of NaN or nothing), and a document that needs a later glTF to be read right (asset.minVersion 3.0).
TEST(HostileModel, GltfZeroRotationAndALaterMinVersionAreErrors) {
    Json zero = triangleGltf();
    zero["nodes"][0]["rotation"] = {0.0, 0.0, 0.0, 0.0};
    expectFailure(writeGltf("zero_rotation_node.gltf", zero), "glTF node 0 has a 'rotation' of zero length");
    Json later = triangleGltf();
    later["asset"]["minVersion"] = "3.0";
    expectFailure(writeGltf("min_version.gltf", later), "glTF document needs glTF 3.0 to be read (asset.minVersion); only 2.0 is supported");
    Json same = triangleGltf();
    same["asset"]["minVersion"] = "2.0";
    same["nodes"][0]["rotation"] = {0.0, 0.0, 0.7071068, 0.7071068};
    const Result<ModelData> ok = importModel(writeGltf("min_version_2.gltf", same));
    EXPECT_TRUE(ok) << ok.diagnostics().str();
}

// Issue #39 case 19 (shear) and glTF's rule that a node matrix is translation x rotation x scale: a sheared or
// projective matrix was decomposed by Assimp into something else without a word. A rotated, unevenly scaled and
// moved matrix (and a zero scale) still imports.
TEST(HostileModel, GltfMatricesThatAreNotTranslationRotationScaleAreErrors) {
    Json shear = triangleGltf();
    shear["nodes"][0]["matrix"] = {1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    const std::string shearPath = writeFile(freshTempFolder() / "shear.gltf", shear.dump(1));
    expectFailure(shearPath, "glTF node 0 has a 'matrix' that shears (its columns are not at right angles)");
    // Positioned at the node: the line after `"nodes": [`, where dump(1) writes its `{`.
    const Diagnostics said = importModel(shearPath).diagnostics();
    ASSERT_FALSE(said.empty());
    const std::string text = shear.dump(1);
    const std::size_t nodes = text.find("\"nodes\"");
    const int nodeLine = 2 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nodes), '\n'));
    EXPECT_EQ(said.items().front().pos.line, nodeLine) << said.str();
    EXPECT_EQ(said.items().front().pos.column, 3) << said.str();  // elements of a top-level array are indented 2
    Json projective = triangleGltf();
    projective["nodes"][0]["matrix"] = {1, 0, 0, 0.2, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    expectFailure(writeGltf("projective.gltf", projective), "glTF node 0 has a 'matrix' that is projective");
    // Rotation of 30 degrees about z, scale (2, 3, 0), translation (5, -1, 2), written as floats.
    const double c = std::cos(0.5235987756), s = std::sin(0.5235987756);
    Json trs = triangleGltf();
    trs["nodes"][0]["matrix"] = {static_cast<float>(2 * c), static_cast<float>(2 * s), 0, 0, static_cast<float>(-3 * s), static_cast<float>(3 * c), 0, 0, 0, 0, 0, 0,
                                 5, -1, 2, 1};
    const Result<ModelData> ok = importModel(writeGltf("trs_matrix.gltf", trs));
    EXPECT_TRUE(ok) << ok.diagnostics().str();
}

// The limit on animation data (with the 1 GiB buffer limit, a file could hold 268M keys): counted from the
// accessors before anything is read.
TEST(HostileModel, GltfAnimationsOverTheValueLimitAreRefused) {
    const float fine[3] = {1.0f, 0.0f, 0.0f};
    Json many = animatedTriangle(fine);
    many["accessors"][3]["count"] = 20'000'000;  // claimed only: the limit is checked before the data
    many["accessors"][2]["count"] = 20'000'000;
    expectFailure(writeGltf("many_keys.gltf", many), "glTF animation 0 brings the file's animation values past 16777216");
}

// Issue #39 case 22: key times that do not increase reached the user in Assimp's words ("mPositionKeys[1].mTime
// (2000.00000) is larger than aiAnimation::mDuration"); equal times too (glTF: strictly increasing).
TEST(HostileModel, GltfKeyTimesThatDoNotIncreaseAreErrors) {
    const float fine[3] = {1.0f, 0.0f, 0.0f};
    expectFailure(writeGltf("decreasing.gltf", animatedTriangle(fine, "translation", {2.0f, 1.0f})),
                  "animations[0].samplers[0]: key time 1 (1 s) is not after key 0 (2 s); glTF requires key times to increase");
    expectFailure(writeGltf("equal.gltf", animatedTriangle(fine, "translation", {0.5f, 0.5f})), "key time 1 (0.5 s) is not after key 0 (0.5 s)");
    expectFailure(writeGltf("nan_time.gltf", animatedTriangle(fine, "translation", {0.0f, std::numeric_limits<float>::quiet_NaN()})),
                  "animations[0].samplers[0]: key time 1 is not finite");
    const Result<ModelData> ok = importModel(writeGltf("increasing.gltf", animatedTriangle(fine, "translation", {0.25f, 0.5f})));
    EXPECT_TRUE(ok) << ok.diagnostics().str();
}

// Issue #39 case 4: a CUBICSPLINE sampler whose output holds as many values as it has keys (it needs three per key)
// made Assimp read past the array (a crash at 2M keys): a preflight error now, as are outputs of the wrong type.
TEST(HostileModel, GltfSamplerOutputsThatDoNotFitTheirKeysAreErrors) {
    const float fine[3] = {1.0f, 0.0f, 0.0f};
    Json cubic = animatedTriangle(fine);
    cubic["animations"][0]["samplers"][0]["interpolation"] = "CUBICSPLINE";
    expectFailure(writeGltf("cubic_short.gltf", cubic),
                  "glTF animation 0 channel 0 (translation) has 2 key times and 2 output values (CUBICSPLINE needs 3 per key: in-tangent, value, out-tangent)");
    Json wrongType = animatedTriangle(fine, "rotation");
    wrongType["animations"][0]["channels"][0]["target"]["path"] = "scale";
    expectFailure(writeGltf("rotation_as_scale.gltf", wrongType), "glTF animation 0 channel 0 (scale) has output values of type VEC4 (expected VEC3)");
    Json times = animatedTriangle(fine);
    times["accessors"][2]["type"] = "VEC2";
    times["accessors"][2]["count"] = 1;
    expectFailure(writeGltf("times_vec2.gltf", times), "glTF animation 0 sampler 0 has an input that is not SCALAR of FLOAT (key times)");
}

// Assimp 5.2 fails on JOINTS_0 and JOINTS_1 of different component types with "elemSize 8 > targetElemSize 4": the
// preflight says what is wrong. A skin without inverseBindMatrices (optional: identity) poses as the spec says.
TEST(HostileModel, GltfSkinEdgeCases) {
    std::ifstream in("data/models/skinned_column.gltf");
    const Json column = Json::parse(in);
    Json mixed = column;
    const int joints1 = mixed["meshes"][0]["primitives"][0]["attributes"]["JOINTS_1"];
    mixed["accessors"][static_cast<std::size_t>(joints1)]["componentType"] = 5121;
    expectFailure(writeGltf("mixed_joints.gltf", mixed), "attribute JOINTS_1 has componentType 5121 and JOINTS_0 has 5123");
    Json fewer = column;  // issue #39 case 19: one inverse bind matrix short (Assimp read past the accessor)
    const int ibm = fewer["skins"][0]["inverseBindMatrices"];
    fewer["accessors"][static_cast<std::size_t>(ibm)]["count"] = fewer["skins"][0]["joints"].size() - 1;
    expectFailure(writeGltf("fewer_inverse_bind.gltf", fewer), "glTF skin 0 has 8 inverse bind matrices for 9 joints (glTF needs one per joint)");
    Json identity = column;
    identity["skins"][0].erase("inverseBindMatrices");
    const Result<ModelData> loaded = importModel(writeGltf("no_inverse_bind.gltf", identity));
    ASSERT_TRUE(loaded) << loaded.diagnostics().str();
    bool skinned = false;
    for (const ModelSkin& skin : loaded->meshSkins)
        for (const glm::mat4& m : skin.inverseBind) {
            skinned = true;
            EXPECT_EQ(m, glm::mat4(1.0f)) << "a missing inverse bind matrix is the identity";
        }
    EXPECT_TRUE(skinned);
    // The same in a .glb (the repaired document is rebuilt around its binary chunk): a triangle skinned to one joint.
    std::vector<std::uint8_t> bin = triangleBuffer();
    const std::uint8_t joints[12] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    const float weights[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
    bin.insert(bin.end(), joints, joints + 12);
    bin.resize(bin.size() + 48);
    std::memcpy(bin.data() + 56, weights, 48);
    Json document = triangleGltf(bin);
    document["buffers"][0].erase("uri");
    document["buffers"][0]["byteLength"] = bin.size();
    document["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 44}, {"byteLength", 12}});
    document["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 56}, {"byteLength", 48}});
    document["accessors"].push_back({{"bufferView", 2}, {"componentType", 5121}, {"count", 3}, {"type", "VEC4"}});
    document["accessors"].push_back({{"bufferView", 3}, {"componentType", 5126}, {"count", 3}, {"type", "VEC4"}});
    document["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] = 2;
    document["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] = 3;
    document["nodes"][0]["skin"] = 0;
    document["nodes"].push_back({{"name", "joint"}, {"translation", {0.0, 1.0, 0.0}}});
    document["scenes"][0]["nodes"].push_back(1);
    document["skins"] = Json::array({{{"joints", {1}}}});
    std::string json = document.dump();
    while (json.size() % 4 != 0) json += ' ';
    std::string glb = "glTF";
    appendU32(glb, 2);
    appendU32(glb, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
    appendU32(glb, static_cast<std::uint32_t>(json.size()));
    glb += "JSON" + json;
    appendU32(glb, static_cast<std::uint32_t>(bin.size()));
    glb += std::string("BIN\0", 4);
    glb.append(bin.begin(), bin.end());
    const Result<ModelData> fromGlb = importModel(writeFile(freshTempFolder() / "no_inverse_bind.glb", glb));
    ASSERT_TRUE(fromGlb) << fromGlb.diagnostics().str();
    std::size_t joined = 0;
    for (const ModelSkin& skin : fromGlb->meshSkins) joined += skin.joints.size();
    EXPECT_EQ(joined, 1u);
}

TEST(HostileModel, MissingFile) { expectFailure("data/models/does_not_exist.obj", "cannot open model file (it does not exist)"); }

TEST(HostileModel, Directory) { expectFailure(freshTempFolder().string(), "is a directory"); }

TEST(HostileModel, EmptyFiles) {
    const auto folder = freshTempFolder();
    for (const char* name : {"empty.obj", "empty.gltf", "empty.glb", "empty.fbx"}) expectFailure(writeFile(folder / name, ""), "model file is empty");
}

TEST(HostileModel, GarbageBytes) {
    const auto folder = freshTempFolder();
    std::uint32_t seed = 1;
    for (const char* name : {"garbage.obj", "garbage.gltf", "garbage.glb", "garbage.fbx", "garbage.ply", "garbage.stl",
                             "garbage.dae", "garbage.bin"})
        for (std::size_t size : {1u, 7u, 100u, 4096u}) expectFailure(writeFile(folder / name, garbage(size, seed++)), "");
}

TEST(HostileModel, GarbageAfterValidHeaders) {
    const auto folder = freshTempFolder();
    expectFailure(writeFile(folder / "json.gltf", "{ \"asset\": {\"version\": \"2.0\"}, " + garbage(200, 5)), "glTF JSON does not parse");
    expectFailure(writeFile(folder / "magic.glb", "glTF" + garbage(200, 6)), "binary glTF");
}

TEST(HostileModel, ObjFaceIndicesOutOfRange) {
    const auto folder = freshTempFolder();
    const std::string vertices = "o foo\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n";
    const char* faces[] = {"f 1 2 7\n", "f -1 -2 -9\n", "f 0 1 2\n", "f 1/5 2/1 3/1\n", "f 1//1 2//9 3//1\n", "f 1 2 99999999999999999999\n",
                           "f 1 2 -99999999999999999999\n"};
    int i = 0;
    for (const char* face : faces) expectFailure(writeFile(folder / ("bad_face_" + std::to_string(i++) + ".obj"), vertices + face), "");
}

TEST(HostileModel, ObjNonFiniteCoordinates) {
    const auto folder = freshTempFolder();
    int i = 0;
    for (const char* value : {"nan", "inf", "-inf", "1e999", "NaN"}) {
        const std::string path = writeFile(folder / ("nan_" + std::to_string(i++) + ".obj"),
                                           std::string("o foo\nv ") + value + " 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        expectFailure(path, "model has a vertex with a non-finite coordinate (NaN or infinity) in mesh 'foo'");
    }
}

TEST(HostileModel, ObjReferencesNameTheLine) {
    const std::string path = writeFile(freshTempFolder() / "lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\n\nf 1/1 2/1 3/4\n");
    expectFailure(path, path + ":6: error: texture coordinate index 4 is out of range (the file has 1)");
}

TEST(HostileModel, GltfNonFiniteBufferData) {
    std::vector<std::uint8_t> buffer = triangleBuffer();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(buffer.data() + 12, &nan, 4);
    expectFailure(writeGltf("nan_position.gltf", triangleGltf(buffer)),
                  "model has a vertex with a non-finite coordinate (NaN or infinity) in mesh 'tri'");
    // Finite positions, and UVs in a buffer of their own with an infinity in them.
    std::vector<std::uint8_t> uvBuffer = triangleBuffer();
    const float uvs[6] = {0, 0, std::numeric_limits<float>::infinity(), 0, 0, 1};
    uvBuffer.resize(44 + sizeof uvs);
    std::memcpy(uvBuffer.data() + 44, uvs, sizeof uvs);
    Json uv = triangleGltf(uvBuffer);
    uv["buffers"][0]["byteLength"] = uvBuffer.size();
    uv["bufferViews"].push_back(Json::parse(R"({"buffer": 0, "byteOffset": 44, "byteLength": 24})"));
    uv["accessors"].push_back(Json::parse(R"({"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"})"));
    uv["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 2;
    expectFailure(writeGltf("inf_uv.gltf", uv), "model has a non-finite texture coordinate (NaN or infinity) in mesh 'tri'");
}

TEST(HostileModel, ObjHugeCoordinates) {
    const std::string path = writeFile(freshTempFolder() / "huge.obj", "v 1e30 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    expectFailure(path, "coordinate of magnitude");
}

TEST(HostileModel, ObjNonFiniteNormalsAndUvs) {
    const auto folder = freshTempFolder();
    expectFailure(writeFile(folder / "normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn nan 0 1\nf 1//1 2//1 3//1\n"), "non-finite normal");
    // (Assimp reads "vt inf" as 0, so non-finite UVs are covered by the glTF case below.)
}

TEST(HostileModel, ObjWithoutTriangles) {
    const auto folder = freshTempFolder();
    // Lines are drawn (glTF modes 1-3; an OBJ's `l`): a file of lines alone loads as one lines mesh.
    const Result<ModelData> lines = importModel(writeFile(folder / "lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n"));
    ASSERT_TRUE(lines.ok()) << lines.diagnostics().str();
    ASSERT_EQ(lines->meshes.size(), 1u);
    EXPECT_EQ(lines->meshes[0].topology, Topology::Lines);
    EXPECT_EQ(lines->meshes[0].indices, (std::vector<std::uint32_t>{0, 1}));
    const Result<ModelData> points = importModel(writeFile(folder / "points.obj", "# three points\nv 0 0 0\nv 1 0 0\nv 0 1 0\np 1 2 3\n"));
    ASSERT_TRUE(points.ok()) << points.diagnostics().str();
    EXPECT_EQ(points->meshes.at(0).topology, Topology::Points);
    expectFailure(writeFile(folder / "nothing.obj", "# only a comment\n"), "model contains no meshes");
}

TEST(HostileModel, ObjManyVerticesOverTheLimit) {
    std::string text;
    for (int i = 0; i < 300; ++i) text += "v " + std::to_string(i) + " 0 0\nv 0 1 0\nv 0 0 1\n";
    for (int i = 0; i < 300; ++i) text += "f " + std::to_string(3 * i + 1) + " " + std::to_string(3 * i + 2) + " " + std::to_string(3 * i + 3) + "\n";
    ModelImportLimits limits;
    limits.maxVertices = 500;
    expectFailure(writeFile(freshTempFolder() / "many.obj", text), "over the limit of 500", limits);
}

TEST(HostileModel, GltfMissingExternalBuffer) {
    Json document = triangleGltf();
    document["buffers"][0]["uri"] = "missing.bin";
    expectFailure(writeGltf("missing_buffer.gltf", document), "glTF buffer 0 refers to 'missing.bin', which does not exist");
}

TEST(HostileModel, GltfExternalBufferTooShort) {
    const auto folder = freshTempFolder();
    writeFile(folder / "short.bin", "12345678");
    Json document = triangleGltf();
    document["buffers"][0]["uri"] = "short.bin";
    expectFailure(writeFile(folder / "short.gltf", document.dump()), "glTF buffer 0 says 44 bytes but 'short.bin' has 8");
}

TEST(HostileModel, GltfDataUriShorterThanByteLength) {
    Json document = triangleGltf();
    document["buffers"][0]["byteLength"] = 4000;
    expectFailure(writeGltf("short_uri.gltf", document), "its data URI holds 44");
}

TEST(HostileModel, GltfWrongAccessorTypes) {
    Json scalar = triangleGltf();
    scalar["accessors"][0]["type"] = "SCALAR";
    expectFailure(writeGltf("scalar_position.gltf", scalar), "attribute POSITION uses accessor 0 of type SCALAR");
    Json bytes = triangleGltf();
    bytes["accessors"][0]["componentType"] = 5121;
    expectFailure(writeGltf("byte_position.gltf", bytes), "expected VEC3 of FLOAT");
    Json floatIndices = triangleGltf();
    floatIndices["meshes"][0]["primitives"][0]["indices"] = 0;
    expectFailure(writeGltf("float_indices.gltf", floatIndices), "expected SCALAR of an unsigned integer type");
    Json unknown = triangleGltf();
    unknown["accessors"][1]["type"] = "VEC7";
    expectFailure(writeGltf("unknown_type.gltf", unknown), "unknown type 'VEC7'");
}

TEST(HostileModel, GltfHugeCounts) {
    Json huge = triangleGltf();
    huge["accessors"][0]["count"] = 4000000000u;
    expectFailure(writeGltf("huge_count.gltf", huge), "glTF accessor 0 has count 4000000000");
    Json past = triangleGltf();
    past["accessors"][0]["count"] = 1000;
    expectFailure(writeGltf("past_view.gltf", past), "glTF accessor 0 needs 1000 elements");
    Json view = triangleGltf();
    view["bufferViews"][1]["byteLength"] = 1u << 30;
    expectFailure(writeGltf("past_buffer.gltf", view), "glTF bufferView 1 covers bytes");
    Json offset = triangleGltf();
    offset["bufferViews"][1]["byteOffset"] = 18446744073709551615ull;
    expectFailure(writeGltf("offset.gltf", offset), "glTF bufferView 1");
    Json buffer = triangleGltf();
    buffer["buffers"][0]["byteLength"] = 18446744073709551615ull;
    expectFailure(writeGltf("huge_buffer.gltf", buffer), "glTF buffer 0 says");
    Json sparse = triangleGltf();
    sparse["accessors"][0]["sparse"] = Json::parse(R"({"count": 100000, "indices": {"bufferView": 1, "componentType": 5123}, "values": {"bufferView": 0}})");
    expectFailure(writeGltf("sparse.gltf", sparse), "sparse count of 100000");
}

TEST(HostileModel, GltfDanglingReferences) {
    Json accessor = triangleGltf();
    accessor["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 99;
    expectFailure(writeGltf("accessor.gltf", accessor), "does not name one of the file's 2 accessors");
    Json mesh = triangleGltf();
    mesh["nodes"][0]["mesh"] = 5;
    expectFailure(writeGltf("mesh.gltf", mesh), "glTF node 0 refers to mesh 5, but the file has 1");
    Json view = triangleGltf();
    view["accessors"][1]["bufferView"] = 7;
    expectFailure(writeGltf("view.gltf", view), "refers to bufferView 7");
    Json scene = triangleGltf();
    scene["scenes"][0]["nodes"] = Json::array({3});
    expectFailure(writeGltf("scene.gltf", scene), "names a node that does not exist");
}

TEST(HostileModel, GltfNodeGraphCycle) {
    Json cycle = triangleGltf();
    cycle["nodes"] = Json::parse(R"([{"mesh": 0, "children": [1]}, {"children": [0]}])");
    expectFailure(writeGltf("cycle.gltf", cycle), "");
    Json self = triangleGltf();
    self["nodes"] = Json::parse(R"([{"mesh": 0, "children": [0]}])");
    expectFailure(writeGltf("self.gltf", self), "");
}

TEST(HostileModel, GltfIndexValuesOutOfRange) {
    expectFailure(writeGltf("index_values.gltf", triangleGltf(triangleBuffer(7))), "");
}

TEST(HostileModel, GltfTransforms) {
    const auto folder = freshTempFolder();
    // JSON has no NaN; 1e400 overflows to infinity when parsed.
    std::string text = triangleGltf().dump();
    text.replace(text.find("{\"mesh\":0}"), 10, "{\"mesh\":0,\"scale\":[1e400,1,1]}");
    expectFailure(writeFile(folder / "inf_scale.gltf", text), "");
    Json huge = triangleGltf();
    huge["nodes"][0]["scale"] = Json::array({1e13, 1, 1});
    expectFailure(writeFile(folder / "huge_scale.gltf", huge.dump()), "beyond the coordinate limit");
}

TEST(HostileModel, GltfStructure) {
    const auto folder = freshTempFolder();
    expectFailure(writeFile(folder / "deep.gltf", std::string(100000, '[') + std::string(100000, ']')), "");
    expectFailure(writeFile(folder / "deep_object.gltf", "{\"asset\": " + std::string(5000, '[') + std::string(5000, ']') + "}"), "nests deeper than 64");
    Json version = triangleGltf();
    version["asset"]["version"] = "1.0";
    expectFailure(writeFile(folder / "v1.gltf", version.dump()), "glTF version '1.0' is not supported");
    expectFailure(writeFile(folder / "array.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"accessors\": 5}"), "'accessors' is not an array");
    expectFailure(writeFile(folder / "no_asset.gltf", "{}"), "no 'asset.version'");
    Json noMeshes = triangleGltf();
    noMeshes.erase("meshes");
    noMeshes["nodes"][0].erase("mesh");
    expectFailure(writeFile(folder / "no_meshes.gltf", noMeshes.dump()), "");
}

TEST(HostileModel, TruncatedGlb) {
    const auto folder = freshTempFolder();
    const std::string glb = triangleGlb();
    for (std::size_t length : {std::size_t{3}, std::size_t{12}, std::size_t{19}, std::size_t{40}, glb.size() / 2, glb.size() - 1}) {
        const std::string path = writeFile(folder / ("cut_" + std::to_string(length) + ".glb"), glb.substr(0, length));
        expectFailure(path, length < 4 ? "" : "truncated binary glTF");
    }
    // The extension does not matter: content decides which checks run.
    expectFailure(writeFile(folder / "renamed.obj", glb.substr(0, glb.size() / 2)), "truncated binary glTF");
}

TEST(HostileModel, GlbBadChunks) {
    const auto folder = freshTempFolder();
    std::string version = triangleGlb();
    version[4] = 1;
    expectFailure(writeFile(folder / "v1.glb", version), "binary glTF version 1 is not supported");
    std::string jsonLength = triangleGlb();
    jsonLength[12] = '\xff';
    jsonLength[13] = '\xff';
    expectFailure(writeFile(folder / "json_length.glb", jsonLength), "the JSON chunk");
    std::string binLength = triangleGlb();
    const std::size_t binHeader = binLength.size() - 44 - 8;
    binLength[binHeader] = '\x7f';
    binLength[binHeader + 1] = '\x7f';
    expectFailure(writeFile(folder / "bin_length.glb", binLength), "the binary chunk says");
}

// A textured material on a primitive without the texture coordinates it reads (glTF-Validator's
// MESH_PRIMITIVE_TOO_FEW_TEXCOORDS; found comparing verdicts with it): a warning, every vertex samples one texel.
TEST(HostileModel, GltfTexturesReadingTexcoordsThePrimitiveLacksAreWarnedAbout) {
    const auto folder = freshTempFolder();
    const std::vector<std::uint8_t> png = encodePng(ImageData::allocate(1, 1, 3, PixelType::U8));
    writeFile(folder / "t.png", std::string(png.begin(), png.end()));
    Json document = triangleGltf();
    document["materials"] = Json::parse(R"([{"name": "skin", "occlusionTexture": {"index": 0, "texCoord": 1}}])");
    document["meshes"][0]["primitives"][0]["material"] = 0;
    document["textures"] = Json::parse(R"([{"source": 0}])");
    document["images"] = Json::parse(R"([{"uri": "t.png"}])");
    const std::string path = writeFile(folder / "no_uv.gltf", document.dump());
    const Result<ModelData> r = importModel(path);
    ASSERT_TRUE(r.ok()) << r.diagnostics().str();
    EXPECT_TRUE(r.diagnostics().contains("meshes[0].primitives[0] is drawn with materials[0] ('skin'), whose occlusionTexture reads TEXCOORD_1, which the "
                                         "primitive does not have"))
        << r.diagnostics().str();
    for (const Diagnostic& d : r.diagnostics().items())
        if (d.message.find("TEXCOORD_1") != std::string::npos) {
            EXPECT_GT(d.pos.line, 0) << "at the model's meshes";
        }
}

// Issue #39 case 22: a .glb whose JSON chunk is not padded to 4 bytes, the binary chunk straight after it, was
// "buffer 0 has no 'uri' and is not the binary chunk of a .glb file" (readers look for it at the next boundary).
TEST(HostileModel, GlbWithAnUnpaddedJsonChunkIsNamed) {
    const std::string glb = triangleGlb(1);
    const std::size_t jsonBytes = static_cast<std::uint8_t>(glb[12]) | static_cast<std::uint8_t>(glb[13]) << 8;
    expectFailure(writeFile(freshTempFolder() / "unpadded.glb", glb), "the JSON chunk is " + std::to_string(jsonBytes) +
                                                                         " bytes, not a multiple of 4, and the binary chunk follows it unpadded");
}

// Issue #39 case 1: a KHR_texture_transform whose offset or scale is not two numbers made Assimp's JSON reader assert
// (SIGABRT); now a positioned error naming the material.
TEST(HostileModel, GltfTextureTransformOfTheWrongShapeIsAnError) {
    const char* bad[] = {"[1]", "[]", "[\"a\", \"b\"]", "[1, 2, 3]", "7"};
    for (const char* value : bad)
        for (const char* field : {"offset", "scale"}) {
            Json document = triangleGltf();
            document["materials"] = Json::parse(std::string(R"([{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform": {")") +
                                                field + "\": " + value + "}}}}}]");
            document["meshes"][0]["primitives"][0]["material"] = 0;
            document["textures"] = Json::parse(R"([{"source": 0}])");
            document["images"] = Json::parse(R"([{"uri": "missing.png"}])");
            document["extensionsUsed"] = {"KHR_texture_transform"};
            expectFailure(writeGltf(std::string("transform_") + field + ".gltf", document),
                          std::string("glTF material 0 has a KHR_texture_transform '") + field + "' that is not two numbers");
        }
    Json rotation = triangleGltf();
    rotation["materials"] = Json::parse(R"([{"normalTexture": {"index": 0, "extensions": {"KHR_texture_transform": {"rotation": "half"}}}}])");
    expectFailure(writeGltf("transform_rotation.gltf", rotation), "glTF material 0 has a KHR_texture_transform 'rotation' that is not a number");
}

// Issue #39 case 3: a node chain 20 000 deep overflowed Assimp's recursive reader, and at 100 000 the cycle check took
// 10 s (quadratic). Now depths are computed once per node (linear) and trees deeper than 1000 levels are refused; a
// chain of exactly 1000 levels still imports.
TEST(HostileModel, GltfNodeChainsDeeperThanTheLimitAreRefused) {
    auto chain = [](std::size_t levels) {
        Json document = triangleGltf();
        Json nodes = Json::array();
        for (std::size_t n = 0; n <= levels; ++n) {
            Json node = Json::object();
            if (n < levels) node["children"] = {n + 1};
            else node["mesh"] = 0;
            nodes.push_back(node);
        }
        document["nodes"] = nodes;
        return document;
    };
    const Result<ModelData> ok = importModel(writeGltf("chain_1000.gltf", chain(1000)));
    EXPECT_TRUE(ok.ok()) << ok.diagnostics().str();
    expectFailure(writeGltf("chain_1001.gltf", chain(1001)), "glTF node 1001 is 1001 levels below its root (the engine reads node trees up to 1000 levels deep)");
    expectFailure(writeGltf("chain_100000.gltf", chain(100000)), "levels below its root");  // was 10 s of cycle check, then a crash
    // A cycle is still found (now by the same linear walk).
    Json cycle = chain(3);
    cycle["nodes"][3]["children"] = {1};
    cycle["scenes"][0]["nodes"] = {0};
    expectFailure(writeGltf("cycle.gltf", cycle), "has two parents");
    Json loop = triangleGltf();
    loop["nodes"] = Json::parse(R"([{"mesh": 0}, {"children": [2]}, {"children": [1]}])");
    expectFailure(writeGltf("loop.gltf", loop), "is its own ancestor (the node graph has a cycle)");
}

// Issue #39 case 6: a skin of 50 000 joints took Assimp 9 s (it compares every bone name with every other); skins are
// limited to 4096 joints.
TEST(HostileModel, GltfSkinsWithTooManyJointsAreRefused) {
    Json document = triangleGltf();
    Json nodes = Json::array({{{"mesh", 0}, {"skin", 0}}});
    Json joints = Json::array();
    for (int j = 1; j <= 4097; ++j) {
        nodes.push_back(Json::object());
        joints.push_back(j);
    }
    document["nodes"] = nodes;
    document["scenes"][0]["nodes"] = Json::array();
    for (int n = 0; n <= 4097; ++n) document["scenes"][0]["nodes"].push_back(n);
    document["skins"] = Json::array({{{"joints", joints}}});
    expectFailure(writeGltf("joints_4097.gltf", document), "glTF skin 0 has 4097 joints (the engine skins with up to 4096 joints a skin)");
}

// Issue #39 case 8: a small .gltf whose buffer claims 5 GiB of a sparse file was read whole (24 s, 5 GB); buffers are
// limited to 1 GiB, checked before anything is read.
TEST(HostileModel, GltfBuffersOverTheSizeLimitAreRefusedBeforeReading) {
    const auto folder = freshTempFolder();
    Json document = triangleGltf();
    document["buffers"][0] = {{"byteLength", 5ull << 30}, {"uri", "huge.bin"}};
    {
        std::ofstream bin(folder / "huge.bin", std::ios::binary);
        const std::vector<std::uint8_t> bytes = triangleBuffer();
        bin.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    }
    std::filesystem::resize_file(folder / "huge.bin", 5ull << 30);  // sparse: no disk used
    expectFailure(writeFile(folder / "huge.gltf", document.dump()), "glTF buffer 0 says 5368709120 bytes (the engine reads buffers of up to 1024 MiB)");
    std::filesystem::remove(folder / "huge.bin");
}

// Issue #39 case 11: the index check read another document than Assimp does. Sparse substitutions of the index
// accessor are now applied before the check; a base64 data URI with characters outside the alphabet (decoders
// disagree on them) and a key repeated in one JSON object (last-wins here, first-wins in Assimp) are errors.
TEST(HostileModel, GltfIndexCheckReadsWhatTheImporterReads) {
    Json sparse = triangleGltf();
    sparse["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 2}});  // u16 0: replace index 0
    sparse["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 14}, {"byteLength", 2}});  // the high half of 1.0f: 16256
    sparse["accessors"][1]["sparse"] = {{"count", 1},
                                        {"indices", {{"bufferView", 2}, {"componentType", 5123}}},
                                        {"values", {{"bufferView", 3}}}};
    expectFailure(writeGltf("sparse_indices.gltf", sparse),
                  "meshes[0].primitives[0]: 1 of 3 indices are out of range (the first, index 0, is 16256; the primitive has 3 vertices)");
    Json junk = triangleGltf();
    std::string uri = junk["buffers"][0]["uri"];
    uri.insert(uri.find(',') + 9, "!*");
    junk["buffers"][0]["uri"] = uri;
    expectFailure(writeGltf("junk_base64.gltf", junk), "glTF buffer 0 has a base64 data URI with a character that is not base64 at character 8 of its data");
    std::string text = triangleGltf().dump();
    text.replace(text.find("\"scene\":0"), 9, "\"scene\":0,\"scene\":7");
    expectFailure(writeFile(test::freshTempFolder() / "duplicate.gltf", text), "glTF JSON repeats the key 'scene' in one object");
}

// Issue #39 case 22 (part): a JSON syntax error says where it is.
TEST(HostileModel, GltfSyntaxErrorsSayLineAndColumn) {
    expectFailure(writeFile(test::freshTempFolder() / "syntax.gltf", "{\n  \"asset\": {\"version\": \"2.0\"},\n  \"nodes\": [{\"mesh\": 0}\n}\n"),
                  "glTF JSON does not parse at line 4, column 1: syntax error");
}

// Issue #39 case 22: what reached the user in Assimp's words ("No suitable reader", "std::bad_alloc") is a positioned
// preflight error: a byte order mark, a strip of one index, a triangle list of whole triangles only.
TEST(HostileModel, GltfByteOrderMarkAndShortIndexListsAreNamed) {
    expectFailure(writeFile(test::freshTempFolder() / "bom.gltf", "\xEF\xBB\xBF" + triangleGltf().dump()),
                  "glTF JSON starts with a UTF-8 byte order mark, which glTF forbids");
    Json strip = triangleGltf();
    strip["meshes"][0]["primitives"][0]["mode"] = 5;
    strip["accessors"][1]["count"] = 1;
    expectFailure(writeGltf("strip_1.gltf", strip), "glTF mesh 0 primitive 0 has 1 indices for a triangle strip (expected at least 3)");
    Json list = triangleGltf();
    list["accessors"][1]["count"] = 2;
    expectFailure(writeGltf("list_2.gltf", list), "glTF mesh 0 primitive 0 has 2 indices for a triangle list (expected a multiple of 3)");
}

// Issue #39 case 10: the preflight and the engine's reader normalised a URI differently ('\\' read as a separator by
// one only), so a file literally named "..\\secret.bin" in the model's folder passed the check while the reader
// opened ../secret.bin outside it. Both now resolve URIs through one function; the outside file is refused.
TEST(HostileModel, GltfUrisAreResolvedOnceForTheCheckAndTheRead) {
    const auto folder = freshTempFolder();
    std::filesystem::create_directories(folder / "model");
    const std::vector<std::uint8_t> bytes = triangleBuffer();
    const std::string buffer(bytes.begin(), bytes.end());
    writeFile(folder / "secret.bin", buffer);              // outside the model's folder
    writeFile(folder / "model" / "..\\secret.bin", buffer);  // a legal file name on Linux, inside it
    Json document = triangleGltf();
    document["buffers"][0]["uri"] = "..\\secret.bin";
    expectFailure(writeFile(folder / "model" / "backslash.gltf", document.dump()), "glTF buffer 0 refers to '..\\secret.bin', which");
}

// Issue #39 case 20: a missing or undecodable glTF texture was an error at data/effects/pbr.effect.yaml:45:3 that
// failed the load. Now a warning at the model's "images" naming the material, the image and why; the material draws
// without that texture (its factor alone).
TEST(HostileModel, GltfTexturesThatCannotBeReadAreWarningsAtTheModel) {
    const auto folder = freshTempFolder();
    writeFile(folder / "garbage.png", garbage(300, 11));
    for (const auto& [uri, why] : {std::pair<std::string, std::string>{"missing.png", "which does not exist"},
                                   {"garbage.png", "but it cannot be decoded"}}) {
        Json document = triangleGltf();
        document["materials"] = Json::parse(R"([{"name": "skin", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}])");
        document["meshes"][0]["primitives"][0]["material"] = 0;
        document["textures"] = Json::parse(R"([{"source": 0}])");
        document["images"] = Json::array({{{"uri", uri}}});
        const std::string path = writeFile(folder / ("texture_" + uri + ".gltf"), document.dump());
        const Result<ModelData> r = importModel(path);
        ASSERT_TRUE(r.ok()) << r.diagnostics().str();
        EXPECT_TRUE(r.diagnostics().contains("uses images[0] '" + uri + "', " + why)) << r.diagnostics().str();
        EXPECT_TRUE(r.diagnostics().contains("it is drawn without it")) << r.diagnostics().str();
        EXPECT_FALSE(r.diagnostics().contains("pbr.effect.yaml")) << r.diagnostics().str();
        bool positioned = false;
        for (const Diagnostic& d : r.diagnostics().items()) positioned = positioned || (d.pos.file == path && d.pos.known());
        EXPECT_TRUE(positioned) << "at the model's line";
        ASSERT_EQ(r.value().pbrMaterials.size(), 1u);
        EXPECT_FALSE(r.value().pbrMaterials[0].baseColorTexture.present());
    }
}

}  // namespace
}  // namespace tessera::asset

namespace tessera::asset {
namespace {

// glTF's rule for extensions: a file that requires one the engine does not implement is refused at that entry (it
// cannot be shown as meant); one it only uses is a warning that says what will look different; one it implements
// (or that changes nothing drawn) says nothing.
TEST(HostileModel, GltfExtensionsRequiredAreRefusedAndExtensionsUsedSayWhatIsMissing) {
    auto withExtensions = [](const Json& used, const Json& required) {
        Json document = triangleGltf();
        document["extensionsUsed"] = used;
        if (!required.is_null()) document["extensionsRequired"] = required;
        return writeGltf("extensions.gltf", document);
    };
    const std::string avif = withExtensions({"KHR_materials_ior", "EXT_texture_avif"}, {"KHR_materials_ior", "EXT_texture_avif"});
    expectFailure(avif, "the model requires glTF extension EXT_texture_avif (extensionsRequired), which the engine does not implement: "
                         "AVIF textures cannot be decoded; a texture without another image is left out");
    {
        const Result<ModelData> r = importModel(avif);
        ASSERT_FALSE(r.ok());
        ASSERT_EQ(r.diagnostics().items().size(), 1u) << r.diagnostics().str();  // ior is implemented: no word about it
        const Diagnostic& d = r.diagnostics().items().front();
        // dump() writes one line: the error is at the second entry of extensionsRequired.
        std::ifstream in(avif);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        EXPECT_EQ(d.pos.line, 1);
        EXPECT_EQ(std::size_t(d.pos.column), text.find("\"EXT_texture_avif\"", text.find("\"extensionsRequired\"")) + 1) << d.str();
    }
    expectFailure(withExtensions({"EXT_made_up"}, {"EXT_made_up"}), "requires glTF extension EXT_made_up (extensionsRequired), which the engine does not implement "
                                                                    "(an extension it does not know)");

    const Result<ModelData> used = importModel(withExtensions({"EXT_texture_avif", "KHR_materials_specular", "EXT_made_up"}, nullptr));
    ASSERT_TRUE(used.ok()) << used.diagnostics().str();
    EXPECT_TRUE(used.diagnostics().contains("the model uses glTF extension EXT_texture_avif, which the engine does not implement: AVIF textures cannot be decoded; a texture without another image is left out"))
        << used.diagnostics().str();
    EXPECT_TRUE(used.diagnostics().contains("EXT_made_up")) << used.diagnostics().str();
    EXPECT_FALSE(used.diagnostics().contains("KHR_materials_specular")) << used.diagnostics().str();
    for (const Diagnostic& d : used.diagnostics().items()) EXPECT_GT(d.pos.column, 0) << d.str();

    const Result<ModelData> implemented = importModel(withExtensions({"KHR_materials_ior", "KHR_draco_mesh_compression"}, {"KHR_materials_ior"}));
    ASSERT_TRUE(implemented.ok()) << implemented.diagnostics().str();
    EXPECT_EQ(implemented.diagnostics().str(), "");
}

}  // namespace
}  // namespace tessera::asset
