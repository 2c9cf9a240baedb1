// glTF animation and skin import against the spec's formulas evaluated independently in double precision
// (tests/common/gltf_spec.hpp reads the documents itself): every interpolation mode on every path, and the skinned
// column's eight influences, joints beside the mesh's node and inverse bind matrices.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gltf_spec.hpp"
#include "tessera/asset/model_import.hpp"

namespace tessera::asset {
namespace {

ModelData load(const std::string& path) {
    Result<ModelData> r = importModel(path);
    EXPECT_TRUE(r.ok()) << r.diagnostics().str();
    EXPECT_EQ(r.diagnostics().str(), "") << "no warnings expected";
    return r.ok() ? r.take() : ModelData{};
}

int node(const ModelData& m, const std::string& name) {
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
        if (m.nodes[i].name == name) return static_cast<int>(i);
    return -1;
}

TEST(GltfAnimation, EveryInterpolationModeAndPathFollowsTheSpec) {
    const ModelData m = load("data/models/interpolation.gltf");
    const test::GltfSpec spec("data/models/interpolation.gltf");
    ASSERT_EQ(m.animations.size(), 2u);
    const ModelAnimation& animation = m.animations[0];
    EXPECT_EQ(animation.name, "interpolation");
    EXPECT_FLOAT_EQ(animation.duration, 3.0f);
    ASSERT_EQ(animation.channels.size(), 9u);
    std::map<AnimationChannel::Interpolation, int> modes;
    for (const AnimationChannel& c : animation.channels) ++modes[c.interpolation];
    EXPECT_EQ(modes[AnimationChannel::Interpolation::Step], 3);
    EXPECT_EQ(modes[AnimationChannel::Interpolation::Linear], 3);
    EXPECT_EQ(modes[AnimationChannel::Interpolation::CubicSpline], 3);
    double worstCubic = 0.0;
    for (int i = 0; i < 20; ++i) {
        const double t = 2.99 * i / 19.0;  // from the first key to just before the last, on and between keys
        std::vector<ModelNode> pose = m.nodes;
        sampleAnimation(animation, static_cast<float>(t), pose);
        for (const char* mode : {"STEP", "LINEAR", "CUBICSPLINE"})
            for (const char* path : {"translation", "rotation", "scale"}) {
                const std::string name = std::string(mode) + " " + path;
                const int n = node(m, name);
                ASSERT_GE(n, 0) << name;
                const glm::dmat4 expected = spec.local(spec.nodeNamed(name), 0, t);
                const glm::mat4 actual = pose[static_cast<std::size_t>(n)].local();
                for (int c = 0; c < 4; ++c)
                    for (int r = 0; r < 4; ++r) {
                        const double error = std::abs(expected[c][r] - actual[c][r]);
                        EXPECT_LT(error, 2e-6) << name << " at t = " << t << " [" << c << "][" << r << "]";
                        if (std::string(mode) == "CUBICSPLINE") worstCubic = std::max(worstCubic, error);
                    }
            }
    }
    // The cubic curves are not the straight line between keys (the test would pass for LINEAR otherwise).
    std::vector<ModelNode> pose = m.nodes;
    sampleAnimation(animation, 1.0f, pose);
    const glm::vec3 cubic = pose[static_cast<std::size_t>(node(m, "CUBICSPLINE translation"))].translation;
    const glm::vec3 linear = pose[static_cast<std::size_t>(node(m, "LINEAR translation"))].translation;
    EXPECT_GT(glm::length(cubic - linear), 0.02f);
}

TEST(GltfAnimation, StepHoldsAndLoopsWrapAtTheDuration) {
    const ModelData m = load("data/models/interpolation.gltf");
    const int n = node(m, "STEP translation");
    std::vector<ModelNode> pose = m.nodes;
    sampleAnimation(m.animations[0], 1.49f, pose);
    EXPECT_NEAR(pose[static_cast<std::size_t>(n)].translation.y, 1.0f, 1e-6f) << "the key at 0.5 s holds until 1.5 s";
    sampleAnimation(m.animations[0], 1.5f, pose);
    EXPECT_NEAR(pose[static_cast<std::size_t>(n)].translation.x, 0.8f, 1e-6f);
    sampleAnimation(m.animations[0], 3.0f + 0.6f, pose);  // 0.6 s into the second loop
    EXPECT_NEAR(pose[static_cast<std::size_t>(n)].translation.y, 1.0f, 1e-6f);
    EXPECT_NEAR(pose[static_cast<std::size_t>(n)].translation.x, 0.0f, 1e-6f);
}

TEST(GltfSkin, EightInfluencesJointsBesideTheMeshAndThePosedVerticesFollowTheSpec) {
    const ModelData m = load("data/models/skinned_column.gltf");
    const test::GltfSpec spec("data/models/skinned_column.gltf");
    const int column = node(m, "column");
    ASSERT_GE(column, 0);
    ASSERT_EQ(m.nodes[static_cast<std::size_t>(column)].meshes.size(), 1u);
    const auto mesh = static_cast<std::size_t>(m.nodes[static_cast<std::size_t>(column)].meshes[0]);
    const MeshData& data = m.meshes[mesh];
    const ModelSkin& skin = m.meshSkins[mesh];
    ASSERT_EQ(skin.joints.size(), 9u);
    ASSERT_EQ(data.skin.size(), data.vertices.size());
    std::size_t eight = 0;
    for (const SkinInfluences& s : data.skin) {
        eight += s.weights[1].w > 0.0f;
        EXPECT_NEAR(s.weights[0].x + s.weights[0].y + s.weights[0].z + s.weights[0].w + s.weights[1].x + s.weights[1].y + s.weights[1].z + s.weights[1].w,
                    1.0f, 1e-5f);
    }
    EXPECT_EQ(eight, data.vertices.size()) << "every vertex has eight joints (JOINTS_1/WEIGHTS_1 read)";
    // The engine's vertices may be reordered by the importer: matched to the file's by rest position.
    const std::vector<glm::dvec3> rest = spec.skinned(spec.nodeNamed("column"), -1, 0.0);
    const test::GltfSpec& s = spec;
    const std::vector<double> filePositions = s.floats(s.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"]);
    std::vector<std::size_t> fileIndex(data.vertices.size());
    for (std::size_t v = 0; v < data.vertices.size(); ++v) {
        double best = 1e30;
        for (std::size_t f = 0; f * 3 < filePositions.size(); ++f) {
            const double d = glm::length(glm::dvec3(filePositions[f * 3], filePositions[f * 3 + 1], filePositions[f * 3 + 2]) - glm::dvec3(data.vertices[v].position));
            if (d < best) best = d, fileIndex[v] = f;
        }
        ASSERT_LT(best, 1e-6);
    }
    double worst = 0.0, moved = 0.0;
    for (double t : {0.0, 0.35, 0.7, 1.3, 1.99}) {
        std::vector<ModelNode> pose = m.nodes;
        sampleAnimation(m.animations[0], static_cast<float>(t), pose);
        std::vector<glm::mat4> joints;
        skinMatrices(skin, worldTransforms(pose), joints);
        const std::vector<glm::dvec3> expected = spec.skinned(spec.nodeNamed("column"), 0, t);
        const std::vector<float>& morphWeights = pose[static_cast<std::size_t>(column)].weights;
        ASSERT_EQ(morphWeights.size(), 2u);
        ASSERT_EQ(data.morphTargets.size(), 2u);
        for (std::size_t v = 0; v < data.vertices.size(); ++v) {
            glm::mat4 blend(0.0f);
            for (int set = 0; set < 2; ++set)
                for (int i = 0; i < 4; ++i) blend += data.skin[v].weights[set][i] * joints[data.skin[v].joints[set][i]];
            glm::vec3 morphed = data.vertices[v].position;
            for (std::size_t k = 0; k < 2; ++k) morphed += morphWeights[k] * data.morphTargets[k].position[v];
            const glm::vec3 p(blend * glm::vec4(morphed, 1.0f));
            worst = std::max(worst, glm::length(glm::dvec3(p) - expected[fileIndex[v]]));
            moved = std::max(moved, glm::length(expected[fileIndex[v]] - rest[fileIndex[v]]));
        }
    }
    EXPECT_LT(worst, 1e-4 * 2.0) << "within 1e-4 of the model's 2 m size";
    EXPECT_GT(moved, 0.2) << "the animation bends the column";
    // At rest the column is where the file puts its vertices (morphed by the mesh's default weights): the mesh
    // node's 3 m in x is not applied.
    EXPECT_LT(glm::length(rest[0] - glm::dvec3(filePositions[0], filePositions[1], filePositions[2])), 1e-6) << "the bottom ring does not bulge";
}

}  // namespace
}  // namespace tessera::asset

namespace tessera::asset {
namespace {

// Khronos's skinned samples (tests/data/models/khronos, with their licences): every vertex posed by the engine's
// import (influences, inverse bind matrices, joints) and animation sampling, at five times, against the spec.
TEST(GltfSkin, KhronosSamplesPoseAsTheSpecSays) {
    for (const char* name : {"SimpleSkin", "RiggedSimple", "RiggedFigure"}) {
        const std::string path = std::string("tests/data/models/khronos/") + name + "/" + name + ".gltf";
        SCOPED_TRACE(path);
        Result<ModelData> imported = importModel(path);
        ASSERT_TRUE(imported) << imported.diagnostics().str();
        const ModelData& m = *imported;
        const test::GltfSpec spec(path);
        int skinnedNode = -1;
        for (std::size_t n = 0; n < spec.doc["nodes"].size() && skinnedNode < 0; ++n)
            if (spec.doc["nodes"][n].contains("skin")) skinnedNode = static_cast<int>(n);
        ASSERT_GE(skinnedNode, 0);
        std::size_t mesh = m.meshes.size();
        for (std::size_t i = 0; i < m.meshes.size(); ++i)
            if (!m.meshSkins[i].joints.empty()) mesh = i;
        ASSERT_LT(mesh, m.meshes.size()) << "a skinned mesh was imported";
        const MeshData& data = m.meshes[mesh];
        const std::vector<glm::dvec3> rest = spec.skinned(skinnedNode, -1, 0.0);
        const std::vector<double> positions = spec.floats(spec.doc["meshes"][spec.doc["nodes"][static_cast<std::size_t>(skinnedNode)]["mesh"].get<std::size_t>()]["primitives"][0]["attributes"]["POSITION"]);
        std::vector<std::size_t> fileIndex(data.vertices.size());
        for (std::size_t v = 0; v < data.vertices.size(); ++v) {
            double best = 1e30;
            for (std::size_t f = 0; f * 3 < positions.size(); ++f) {
                const double d = glm::length(glm::dvec3(positions[f * 3], positions[f * 3 + 1], positions[f * 3 + 2]) - glm::dvec3(data.vertices[v].position));
                if (d < best) best = d, fileIndex[v] = f;
            }
            ASSERT_LT(best, 1e-5);
        }
        glm::dvec3 low(1e30), high(-1e30);
        for (const glm::dvec3& p : rest) low = glm::min(low, p), high = glm::max(high, p);
        const double size = glm::length(high - low);
        const double duration = m.animations.empty() ? 1.0 : m.animations[0].duration;
        double worst = 0.0, moved = 0.0;
        for (int i = 0; i < 5; ++i) {
            const double t = duration * (0.05 + 0.9 * i / 4.0);
            std::vector<ModelNode> pose = m.nodes;
            if (!m.animations.empty()) sampleAnimation(m.animations[0], static_cast<float>(t), pose);
            std::vector<glm::mat4> joints;
            skinMatrices(m.meshSkins[mesh], worldTransforms(pose), joints);
            const std::vector<glm::dvec3> expected = spec.skinned(skinnedNode, 0, t);
            for (std::size_t v = 0; v < data.vertices.size(); ++v) {
                glm::mat4 blend(0.0f);
                float total = 0.0f;
                for (int set = 0; set < 2; ++set)
                    for (int k = 0; k < 4; ++k) blend += data.skin[v].weights[set][k] * joints[data.skin[v].joints[set][k]], total += data.skin[v].weights[set][k];
                const glm::dvec3 p = total > 0.0f ? glm::dvec3(blend * glm::vec4(data.vertices[v].position, 1.0f)) : glm::dvec3(data.vertices[v].position);
                worst = std::max(worst, glm::length(p - expected[fileIndex[v]]));
                moved = std::max(moved, glm::length(expected[fileIndex[v]] - rest[fileIndex[v]]));
            }
        }
        std::printf("%s: %zu vertices, %zu joints, worst %.2e of its size %.3f, moves up to %.3f\n", name, data.vertices.size(), m.meshSkins[mesh].joints.size(),
                    worst, size, moved);
        EXPECT_LT(worst, 1e-4 * size);
        EXPECT_GT(moved, 0.01 * size) << "the animation moves it";
    }
}

}  // namespace
}  // namespace tessera::asset

namespace tessera::asset {
namespace {

// TEXCOORD_0 and COLOR_0 targets (Assimp 5.2 reads neither): the imported displacements against the file's accessors
// read by the spec evaluator, vertices matched by rest position; v displacements change sign (the engine's v runs up).
TEST(GltfMorph, TexcoordAndColorTargetsAreReadAsTheFileHoldsThem) {
    const std::string path = "data/models/morph_uv_color.gltf";
    Result<ModelData> imported = importModel(path);
    ASSERT_TRUE(imported) << imported.diagnostics().str();
    EXPECT_FALSE(imported.diagnostics().contains("does not morph")) << imported.diagnostics().str();
    const test::GltfSpec spec(path);
    const nlohmann::json& primitive = spec.doc["meshes"][0]["primitives"][0];
    const std::vector<double> baseP = spec.floats(primitive["attributes"]["POSITION"].get<int>());
    const std::vector<double> uvDelta = spec.floats(primitive["targets"][0]["TEXCOORD_0"].get<int>());
    const std::vector<double> colorDelta = spec.floats(primitive["targets"][1]["COLOR_0"].get<int>());
    const MeshData& data = imported->meshes.at(0);
    ASSERT_EQ(data.morphTargets.size(), 2u);
    const MorphTarget& uv = data.morphTargets[0];
    const MorphTarget& color = data.morphTargets[1];
    ASSERT_EQ(uv.uv0.size(), data.vertices.size());
    ASSERT_EQ(color.color.size(), data.vertices.size());
    EXPECT_TRUE(uv.color.empty() && color.uv0.empty() && uv.uv1.empty()) << "only what each target moves";
    for (std::size_t v = 0; v < data.vertices.size(); ++v) {
        std::size_t f = 0;
        for (; f * 3 < baseP.size(); ++f)
            if (glm::length(glm::dvec3(baseP[f * 3], baseP[f * 3 + 1], baseP[f * 3 + 2]) - glm::dvec3(data.vertices[v].position)) < 1e-6) break;
        ASSERT_LT(f * 3, baseP.size()) << "vertex " << v << " is one of the file's";
        EXPECT_FLOAT_EQ(uv.uv0[v].x, static_cast<float>(uvDelta[f * 2])) << v;
        EXPECT_FLOAT_EQ(uv.uv0[v].y, static_cast<float>(-uvDelta[f * 2 + 1])) << v;
        for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(color.color[v][c], static_cast<float>(colorDelta[f * 3 + static_cast<std::size_t>(c)])) << v;
        EXPECT_EQ(color.color[v].a, 0.0f) << "a VEC3 colour target leaves alpha";
    }
}

// Khronos's morph samples: the imported displacements weighted by the animated weights, against the spec.
TEST(GltfMorph, KhronosSamplesMorphAsTheSpecSays) {
    for (const char* name : {"SimpleMorph", "AnimatedMorphCube"}) {
        const std::string path = std::string("tests/data/models/khronos/") + name + "/" + name + ".gltf";
        SCOPED_TRACE(path);
        Result<ModelData> imported = importModel(path);
        ASSERT_TRUE(imported) << imported.diagnostics().str();
        EXPECT_EQ(imported.diagnostics().str(), "");
        const ModelData& m = *imported;
        const test::GltfSpec spec(path);
        int morphNode = -1;
        for (std::size_t n = 0; n < m.nodes.size(); ++n)
            if (!m.nodes[n].meshes.empty() && !m.meshes[static_cast<std::size_t>(m.nodes[n].meshes[0])].morphTargets.empty()) morphNode = static_cast<int>(n);
        ASSERT_GE(morphNode, 0);
        const int gltfNode = spec.nodeNamed(m.nodes[static_cast<std::size_t>(morphNode)].name) >= 0 ? spec.nodeNamed(m.nodes[static_cast<std::size_t>(morphNode)].name) : 0;
        const MeshData& data = m.meshes[static_cast<std::size_t>(m.nodes[static_cast<std::size_t>(morphNode)].meshes[0])];
        ASSERT_EQ(data.morphTargets.size(), 2u);
        // Vertices matched to the file's by rest position and normal (a cube repeats positions across faces).
        const std::vector<glm::dvec3> restP = spec.morphed(gltfNode, -1, 0.0);
        const bool normals = spec.doc["meshes"][0]["primitives"][0]["attributes"].contains("NORMAL");
        const std::vector<double> baseP = spec.floats(spec.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"]);
        const std::vector<double> baseN = normals ? spec.floats(spec.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"]) : std::vector<double>();
        std::vector<std::size_t> fileIndex(data.vertices.size());
        for (std::size_t v = 0; v < data.vertices.size(); ++v) {
            double best = 1e30;
            for (std::size_t f = 0; f * 3 < baseP.size(); ++f) {
                double d = glm::length(glm::dvec3(baseP[f * 3], baseP[f * 3 + 1], baseP[f * 3 + 2]) - glm::dvec3(data.vertices[v].position));
                if (normals) d += glm::length(glm::dvec3(baseN[f * 3], baseN[f * 3 + 1], baseN[f * 3 + 2]) - glm::dvec3(data.vertices[v].normal));
                if (d < best) best = d, fileIndex[v] = f;
            }
            ASSERT_LT(best, 1e-5);
        }
        double worst = 0.0, worstNormal = 0.0, moved = 0.0;
        const double duration = m.animations.at(0).duration;
        for (int i = 0; i < 7; ++i) {
            const double t = duration * (0.02 + 0.96 * i / 6.0);
            std::vector<ModelNode> pose = m.nodes;
            sampleAnimation(m.animations[0], static_cast<float>(t), pose);
            const std::vector<float>& w = pose[static_cast<std::size_t>(morphNode)].weights;
            ASSERT_EQ(w.size(), 2u);
            const std::vector<glm::dvec3> expected = spec.morphed(gltfNode, 0, t);
            const std::vector<glm::dvec3> expectedN = normals ? spec.morphed(gltfNode, 0, t, "NORMAL") : std::vector<glm::dvec3>();
            for (std::size_t v = 0; v < data.vertices.size(); ++v) {
                glm::vec3 p = data.vertices[v].position, n = data.vertices[v].normal;
                for (std::size_t k = 0; k < 2; ++k) {
                    if (!data.morphTargets[k].position.empty()) p += w[k] * data.morphTargets[k].position[v];
                    if (!data.morphTargets[k].normal.empty()) n += w[k] * data.morphTargets[k].normal[v];
                }
                worst = std::max(worst, glm::length(glm::dvec3(p) - expected[fileIndex[v]]));
                moved = std::max(moved, glm::length(expected[fileIndex[v]] - restP[fileIndex[v]]));
                if (normals)
                    worstNormal = std::max(worstNormal, glm::degrees(std::acos(std::min(1.0, glm::dot(glm::normalize(glm::dvec3(n)), expectedN[fileIndex[v]])))));
            }
        }
        std::printf("%s: %zu vertices, worst %.2e m, normals within %.4f degrees, moves up to %.3f\n", name, data.vertices.size(), worst, worstNormal, moved);
        glm::dvec3 low(1e30), high(-1e30);
        for (const glm::dvec3& p : restP) low = glm::min(low, p), high = glm::max(high, p);
        EXPECT_LT(worst, 1e-4 * glm::length(high - low));
        EXPECT_LT(worstNormal, 0.1);
        EXPECT_GT(moved, 0.2 * glm::length(high - low)) << "the animation moves it";
    }
}

}  // namespace
}  // namespace tessera::asset

namespace tessera::asset {
namespace {

// Control: speed, offset, loop or clamp; and two animations blended by weight.
TEST(GltfAnimation, TimeMappingAndBlending) {
    const ModelData m = load("data/models/interpolation.gltf");
    const ModelAnimation& a = m.animations[0];
    EXPECT_FLOAT_EQ(animationTime(a, 1.0f, 2.0f, 0.5f, true), 2.5f);
    EXPECT_FLOAT_EQ(animationTime(a, 2.0f, 2.0f, 0.5f, true), 1.5f) << "4.5 s loops to 1.5 s";
    EXPECT_FLOAT_EQ(animationTime(a, 2.0f, 2.0f, 0.5f, false), 3.0f) << "clamped at the last key";
    EXPECT_FLOAT_EQ(animationTime(a, 1.0f, -1.0f, 0.0f, true), 2.0f) << "backwards from the end";
    EXPECT_FLOAT_EQ(animationTime(a, 1.0f, -1.0f, 0.0f, false), 0.0f);
    const int cube = node(m, "LINEAR translation");
    std::vector<ModelNode> first = m.nodes, second = m.nodes, blended = m.nodes;
    sampleAnimationAt(m.animations[0], 1.0f, first);
    sampleAnimationAt(m.animations[1], 1.0f, second);
    blendPoses({{&first, 3.0f}, {&second, 1.0f}}, blended);
    const glm::vec3 want = 0.75f * first[static_cast<std::size_t>(cube)].translation + 0.25f * second[static_cast<std::size_t>(cube)].translation;
    EXPECT_LT(glm::length(blended[static_cast<std::size_t>(cube)].translation - want), 1e-6f);
    EXPECT_NEAR(second[static_cast<std::size_t>(cube)].translation.y, 2.0f / 3.0f, 1e-6f);
    // A rotation only one animation moves is blended with the other's rest rotation, on the shorter arc.
    const int turning = node(m, "LINEAR rotation");
    const glm::quat q = first[static_cast<std::size_t>(turning)].rotation;
    const glm::quat b = blended[static_cast<std::size_t>(turning)].rotation;
    EXPECT_NEAR(glm::length(glm::vec4(b.x, b.y, b.z, b.w)), 1.0f, 1e-6f);
    const float angle = 2.0f * std::acos(std::min(1.0f, std::abs(glm::dot(q, glm::quat(1, 0, 0, 0)))));
    const float blendedAngle = 2.0f * std::acos(std::min(1.0f, std::abs(glm::dot(b, glm::quat(1, 0, 0, 0)))));
    EXPECT_GT(blendedAngle, 0.5f * angle);
    EXPECT_LT(blendedAngle, angle);
}

}  // namespace
}  // namespace tessera::asset

namespace tessera::asset {
namespace {

// KHR_animation_pointer: each pointer of the generated file read as its target (material parameter and component,
// light and camera property, a node's translation), its values sampled as the spec's sampler gives them.
TEST(GltfAnimation, PointersReadAsTheirTargetsAndSampleAsTheSpecSays) {
    const ModelData m = load("data/models/animation_pointer.gltf");
    const test::GltfSpec spec("data/models/animation_pointer.gltf");
    ASSERT_EQ(m.animations.size(), 1u);
    const ModelAnimation& a = m.animations[0];
    ASSERT_EQ(a.channels.size(), 7u);
    using K = AnimationPointer::Kind;
    using P = AnimationChannel::Property;
    struct Want {
        P property;
        K kind;
        int index;
        const char* name;
        int component, width;
    };
    const Want want[] = {{P::Pointer, K::Material, 0, "baseColorFactor", 0, 4}, {P::Pointer, K::Material, 0, "baseColorUvTransform", 0, 2},
                         {P::Pointer, K::Light, 0, "color", 0, 3},              {P::Pointer, K::Light, 0, "intensity", 0, 1},
                         {P::Pointer, K::Light, 0, "outerCone", 0, 1},          {P::Pointer, K::Camera, 0, "yfov", 0, 1},
                         {P::Translation, K::Material, -1, "", 0, 3}};
    for (std::size_t c = 0; c < 7; ++c) {
        const AnimationChannel& ch = a.channels[c];
        EXPECT_EQ(ch.property, want[c].property) << c;
        EXPECT_EQ(ch.width, want[c].width) << c;
        if (ch.property == P::Pointer) {
            EXPECT_EQ(ch.pointer.kind, want[c].kind) << c;
            EXPECT_EQ(ch.pointer.index, want[c].index) << c;
            EXPECT_EQ(ch.pointer.property, want[c].name) << c;
            EXPECT_EQ(ch.pointer.component, want[c].component) << c;
        } else {
            EXPECT_EQ(ch.node, node(m, "lamp"));
        }
        for (double t : {0.0, 0.3, 1.0, 1.7, 2.5}) {
            float got[4] = {};
            ch.sample(static_cast<float>(t), got);
            const std::vector<double> expected = spec.sample(0, static_cast<int>(c), t);
            ASSERT_EQ(expected.size(), static_cast<std::size_t>(ch.width));
            for (int i = 0; i < ch.width; ++i) EXPECT_NEAR(got[i], expected[static_cast<std::size_t>(i)], 1e-6) << "channel " << c << " at " << t;
        }
    }
}

// Pointers the engine cannot follow are a warning each (naming the pointer and why) and left out; the rest play.
TEST(GltfAnimation, UnsupportedPointersAreNamedAndLeftOut) {
    nlohmann::json doc = nlohmann::json::parse(std::ifstream("data/models/animation_pointer.gltf"));
    auto& channels = doc["animations"][0]["channels"];
    for (const char* pointer : {"/materials/0/extensions/KHR_materials_pbrSpecularGlossiness/glossinessFactor", "/materials/7/alphaCutoff", "/nodes/99/translation",
                                "/meshes/0/weights", "/cameras/0/perspective/aspectRatio", "materials/0/alphaCutoff"})
        channels.push_back({{"sampler", 3}, {"target", {{"path", "pointer"}, {"extensions", {{"KHR_animation_pointer", {{"pointer", pointer}}}}}}}});
    const std::string path = ::testing::TempDir() + "/pointer_unsupported.gltf";
    std::ofstream(path) << doc.dump();
    Result<ModelData> r = importModel(path);
    ASSERT_TRUE(r.ok()) << r.diagnostics().str();
    const std::string messages = r.diagnostics().str();
    for (const char* why : {"'/materials/0/extensions/KHR_materials_pbrSpecularGlossiness/glossinessFactor' animates a material property the engine does not animate",
                            "'/materials/7/alphaCutoff' names a material the file does not have", "'/nodes/99/translation' names a node the file does not have",
                            "'/meshes/0/weights' points at something the engine does not animate",
                            "'/cameras/0/perspective/aspectRatio' animates a camera property other than", "'materials/0/alphaCutoff' points at something"})
        EXPECT_NE(messages.find(why), std::string::npos) << why << "\n" << messages;
    EXPECT_EQ(r.value().animations.at(0).channels.size(), 7u) << "the supported ones play";
}

}  // namespace
}  // namespace tessera::asset

namespace tessera::asset {
namespace {

// Morph targets of sets the engine does not draw (TEXCOORD_2, COLOR_1) are named, and a TEXCOORD_0 target on a mesh
// without texture coordinates has nothing to displace: warnings, the rest of the morph still plays.
TEST(GltfMorph, TargetsOfSetsTheEngineDoesNotDrawAreNamed) {
    nlohmann::json doc = nlohmann::json::parse(std::ifstream("tests/data/models/khronos/SimpleMorph/SimpleMorph.gltf"));
    for (const auto& buffer : doc["buffers"])  // the copy goes beside its buffer files
        if (buffer.contains("uri") && buffer["uri"].get<std::string>().rfind("data:", 0) != 0)
            std::filesystem::copy_file("tests/data/models/khronos/SimpleMorph/" + buffer["uri"].get<std::string>(),
                                       ::testing::TempDir() + "/" + buffer["uri"].get<std::string>(), std::filesystem::copy_options::overwrite_existing);
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 8}, {"byteLength", 24}});
    doc["accessors"].push_back({{"bufferView", doc["bufferViews"].size() - 1}, {"componentType", 5126}, {"count", 3}, {"type", "VEC2"}});
    doc["meshes"][0]["primitives"][0]["targets"][1]["TEXCOORD_0"] = doc["accessors"].size() - 1;
    doc["meshes"][0]["primitives"][0]["targets"][0]["TEXCOORD_2"] = doc["accessors"].size() - 1;
    const std::string path = ::testing::TempDir() + "/morph_texcoord.gltf";
    std::ofstream(path) << doc.dump();
    Result<ModelData> r = importModel(path);
    ASSERT_TRUE(r.ok()) << r.diagnostics().str();
    EXPECT_TRUE(r.diagnostics().contains("meshes[0].primitives[0].targets[0] displaces TEXCOORD_2, which the engine does not morph")) << r.diagnostics().str();
    EXPECT_TRUE(r.diagnostics().contains("meshes[0] target 1's TEXCOORD_0 displacement has no base set to displace; it is left out")) << r.diagnostics().str();
    std::size_t targets = 0;
    for (const MeshData& m : r.value().meshes) targets += m.morphTargets.size();
    EXPECT_EQ(targets, 2u);
}

}  // namespace
}  // namespace tessera::asset
