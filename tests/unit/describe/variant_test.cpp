// Pass variants derived by rule from the forward stages (effect_desc.cpp).
#include <algorithm>

#include <gtest/gtest.h>

#include "descriptor_test_support.hpp"
#include "tessera/describe/effect_parser.hpp"

namespace tessera::describe {
namespace {

using test::document;
using test::failureOf;
using test::firstError;

// Parsed with its defaults but not validated: validation resolves every variant itself, and these tests
// look at resolveVariant alone.
EffectDesc effectOf(const std::string& text) {
    auto effect = parseEffect(document("v.effect.yaml", text));
    if (!effect) {
        ADD_FAILURE() << effect.diagnostics().str();
        return {};
    }
    EffectDesc e = effect.take();
    applyEffectDefaults(e);
    return e;
}

const std::string kTessellated = "schema: effect/1\nstages:\n  vertex: s/t.vert\n  tess_control: s/t.tesc\n"
                                 "  tess_evaluation: s/t.tese\n  fragment: s/t.frag\n"
                                 "state: {cull: none, blend: alpha, depth_test: off, depth_write: false}\n";

bool hasDefine(const VariantDesc& v, const std::string& name) {
    return std::any_of(v.defines.begin(), v.defines.end(), [&](const Define& d) { return d.name == name && d.value == "1"; });
}

std::string stagePath(const VariantDesc& v, Stage s) {
    const auto& ref = v.stages[static_cast<std::size_t>(s)];
    return ref ? ref->path : std::string("<none>");
}

TEST(Variants, SurfacesHaveEveryShadowVariantPostEffectsOnlyForward) {
    EXPECT_EQ(variantsOf(effectOf(kTessellated)),
              (std::vector<PassKind>{PassKind::Forward, PassKind::Shadow, PassKind::ShadowCube, PassKind::ShadowCubeInstanced,
                                     PassKind::ShadowCubeFace, PassKind::Motion}));
    EXPECT_EQ(variantsOf(effectOf("schema: effect/1\nkind: post\nstages: {vertex: a, fragment: b}\n")),
              std::vector<PassKind>{PassKind::Forward});
}

TEST(Variants, ShadowFalseTurnsOffEveryShadowVariant) {
    EXPECT_EQ(variantsOf(effectOf(kTessellated + "passes: {shadow: false}\n")), (std::vector<PassKind>{PassKind::Forward, PassKind::Motion}));
    EXPECT_EQ(variantsOf(effectOf(kTessellated + "passes: {shadow_cube: false}\n")),
              (std::vector<PassKind>{PassKind::Forward, PassKind::Shadow, PassKind::ShadowCubeInstanced, PassKind::ShadowCubeFace, PassKind::Motion}));
}

// The motion variant (temporal anti-aliasing): the effect's geometry stages with the engine's fragment stage, drawn
// opaque with depth; built on demand; `motion: false` turns it off.
TEST(Variants, TheMotionVariantKeepsTheGeometryStagesAndWritesColourAndDepth) {
    const EffectDesc e = effectOf(kTessellated);
    auto v = resolveVariant(e, PassKind::Motion);
    ASSERT_TRUE(v) << v.diagnostics().str();
    EXPECT_EQ(stagePath(*v, Stage::Fragment), "shaders/engine/motion.frag");
    EXPECT_EQ(stagePath(*v, Stage::TessEvaluation), "s/t.tese");
    EXPECT_TRUE(hasDefine(*v, "TESSERA_PASS_MOTION"));
    EXPECT_FALSE(hasDefine(*v, "TESSERA_PASS_SHADOW_ANY"));
    EXPECT_EQ(v->state.blend, BlendMode::Off);
    EXPECT_TRUE(v->state.colorWrite);
    EXPECT_TRUE(v->state.depthWrite);
    EXPECT_NE(v->state.depthTest, DepthTest::Off) << "the effect's state had depth_test: off";
    EXPECT_TRUE(isBuiltOnDemand(PassKind::Motion));
    EXPECT_FALSE(isBuiltOnDemand(PassKind::Shadow));
    const std::vector<PassKind> without = variantsOf(effectOf(kTessellated + "passes: {motion: false}\n"));
    EXPECT_EQ(std::count(without.begin(), without.end(), PassKind::Motion), 0);
    // A geometry stage of its own would not hand the motion on: no motion variant unless `motion:` says how.
    const std::vector<PassKind> geometry = variantsOf(effectOf("schema: effect/1\nstages: {vertex: a.vert, geometry: a.geom, fragment: a.frag}\n"));
    EXPECT_EQ(std::count(geometry.begin(), geometry.end(), PassKind::Motion), 0);
}

TEST(Variants, ForwardKeepsTheEffectsStagesAndState) {
    const EffectDesc e = effectOf(kTessellated);
    auto v = resolveVariant(e, PassKind::Forward);
    ASSERT_TRUE(v) << v.diagnostics().str();
    EXPECT_EQ(stagePath(*v, Stage::Fragment), "s/t.frag");
    EXPECT_EQ(v->state.blend, describe::BlendMode::Alpha);
    EXPECT_TRUE(hasDefine(*v, "TESSERA_PASS_FORWARD"));
    EXPECT_FALSE(hasDefine(*v, "TESSERA_PASS_SHADOW_ANY"));
    EXPECT_EQ(v->patchVertices, 4);
}

TEST(Variants, ShadowKeepsTheGeometryStagesAndReplacesTheFragmentStage) {
    const EffectDesc e = effectOf(kTessellated);
    auto v = resolveVariant(e, PassKind::Shadow);
    ASSERT_TRUE(v) << v.diagnostics().str();
    EXPECT_EQ(stagePath(*v, Stage::Vertex), "s/t.vert");
    EXPECT_EQ(stagePath(*v, Stage::TessControl), "s/t.tesc");
    EXPECT_EQ(stagePath(*v, Stage::TessEvaluation), "s/t.tese");
    EXPECT_EQ(stagePath(*v, Stage::Geometry), "<none>");
    EXPECT_EQ(stagePath(*v, Stage::Fragment), "shaders/engine/shadow_depth.frag");
    EXPECT_EQ(v->patchVertices, 4);
    // Depth only, whatever the forward state says.
    EXPECT_EQ(v->state.blend, describe::BlendMode::Off);
    EXPECT_FALSE(v->state.colorWrite);
    EXPECT_TRUE(v->state.depthWrite);
    EXPECT_EQ(v->state.depthTest, describe::DepthTest::Less);
    EXPECT_EQ(v->state.cull, describe::CullMode::None);
    EXPECT_TRUE(hasDefine(*v, "TESSERA_PASS_SHADOW"));
    EXPECT_TRUE(hasDefine(*v, "TESSERA_PASS_SHADOW_ANY"));
    EXPECT_FALSE(hasDefine(*v, "TESSERA_PASS_SHADOW_CUBE"));
}

TEST(Variants, LayeredCubeAddsTheEngineGeometryStage) {
    auto v = resolveVariant(effectOf(kTessellated), PassKind::ShadowCube);
    ASSERT_TRUE(v) << v.diagnostics().str();
    EXPECT_EQ(stagePath(*v, Stage::TessEvaluation), "s/t.tese");
    EXPECT_EQ(stagePath(*v, Stage::Geometry), "shaders/engine/shadow_cube.geom");
    EXPECT_EQ(stagePath(*v, Stage::Fragment), "shaders/engine/shadow_cube.frag");
    EXPECT_TRUE(hasDefine(*v, "TESSERA_PASS_SHADOW_CUBE_LAYERED"));
    EXPECT_TRUE(hasDefine(*v, "TESSERA_PASS_SHADOW_CUBE"));
    EXPECT_FALSE(v->needsViewportLayer);
}

TEST(Variants, InstancedAndSixPassCubesNeedNoGeometryStage) {
    auto instanced = resolveVariant(effectOf(kTessellated), PassKind::ShadowCubeInstanced);
    ASSERT_TRUE(instanced);
    EXPECT_EQ(stagePath(*instanced, Stage::Geometry), "<none>");
    EXPECT_TRUE(instanced->needsViewportLayer);
    auto face = resolveVariant(effectOf(kTessellated), PassKind::ShadowCubeFace);
    ASSERT_TRUE(face);
    EXPECT_EQ(stagePath(*face, Stage::Geometry), "<none>");
    EXPECT_FALSE(face->needsViewportLayer);
    EXPECT_TRUE(hasDefine(*face, "TESSERA_PASS_SHADOW_CUBE_FACE"));
}

const std::string kWithGeometry = "schema: effect/1\nstages:\n  vertex: s/g.vert\n  geometry: s/g.geom\n  fragment: s/g.frag\n";

TEST(Variants, LayeredCubeFailsWhenTheEffectHasItsOwnGeometryStage) {
    const auto d = failureOf(resolveVariant(effectOf(kWithGeometry), PassKind::ShadowCube));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d),
              "v.effect.yaml:4:13: error: the layered cube shadow pass needs the engine's geometry stage, but this effect has its "
              "own; override passes.shadow_cube.stages.geometry or disable it with 'shadow_cube: false'");
    // The other variants keep the effect's geometry stage.
    auto shadow = resolveVariant(effectOf(kWithGeometry), PassKind::Shadow);
    ASSERT_TRUE(shadow);
    EXPECT_EQ(stagePath(*shadow, Stage::Geometry), "s/g.geom");
}

TEST(Variants, ValidationResolvesEveryVariantSoTheConflictIsALoadError) {
    // Reported when the descriptor is read, with no GL and nothing compiled, not when the cube pass first draws.
    const auto d = failureOf(readEffect(document("v.effect.yaml", kWithGeometry)));
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(firstError(d),
              "v.effect.yaml:4:13: error: the layered cube shadow pass needs the engine's geometry stage, but this effect has its "
              "own; override passes.shadow_cube.stages.geometry or disable it with 'shadow_cube: false'");
}

TEST(Variants, OverrideResolvesTheGeometryConflict) {
    const EffectDesc e = effectOf(kWithGeometry + "passes:\n  shadow_cube:\n    stages: {geometry: s/g_cube.geom}\n"
                                                  "    defines: {CUBE_TRICK: 1}\n");
    auto v = resolveVariant(e, PassKind::ShadowCube);
    ASSERT_TRUE(v) << v.diagnostics().str();
    EXPECT_EQ(stagePath(*v, Stage::Geometry), "s/g_cube.geom");
    EXPECT_EQ(stagePath(*v, Stage::Fragment), "shaders/engine/shadow_cube.frag");
    EXPECT_TRUE(hasDefine(*v, "CUBE_TRICK"));
}

TEST(Variants, OverrideStateChangesOnlyWhatItNamesAndStaysDepthOnly) {
    // The forward state is a transparent one (no depth test, no depth write, blending); a shadow pass that
    // only asks for front-face culling must still write depth, or the object casts no shadow.
    const EffectDesc e = effectOf(kTessellated + "passes:\n  shadow: {state: {cull: front, polygon_offset: [2, 4]}}\n");
    auto v = resolveVariant(e, PassKind::Shadow);
    ASSERT_TRUE(v) << v.diagnostics().str();
    EXPECT_EQ(v->state.cull, describe::CullMode::Front);
    EXPECT_EQ(v->state.polygonOffsetFactor, 2.0f);
    EXPECT_EQ(v->state.polygonOffsetUnits, 4.0f);
    EXPECT_EQ(v->state.blend, describe::BlendMode::Off);
    EXPECT_FALSE(v->state.colorWrite);
    EXPECT_TRUE(v->state.depthWrite);
    EXPECT_EQ(v->state.depthTest, describe::DepthTest::Less);
    // The forward pass is untouched by a shadow override.
    auto forward = resolveVariant(e, PassKind::Forward);
    ASSERT_TRUE(forward);
    EXPECT_EQ(forward->state.cull, describe::CullMode::None);
    EXPECT_FALSE(forward->state.depthWrite);
}

}  // namespace
}  // namespace tessera::describe
