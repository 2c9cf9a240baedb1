// Effect descriptors: one test per error kind, each checking the message text and its line and column.
#include <gtest/gtest.h>

#include "descriptor_test_support.hpp"
#include "tessera/describe/effect_parser.hpp"

namespace tessera::describe {
namespace {

using test::document;
using test::failureOf;
using test::firstError;

// Four lines; what a test appends starts on line 5.
const std::string kBase =
    "schema: effect/1\n"
    "stages:\n"
    "  vertex: shaders/engine/fullscreen.vert\n"
    "  fragment: shaders/post/tonemap.frag\n";

Diagnostics errorsOf(const std::string& text) { return failureOf(readEffect(document("t.effect.yaml", text))); }

TEST(EffectParser, MinimalEffectParses) {
    auto effect = readEffect(document("t.effect.yaml", kBase));
    ASSERT_TRUE(effect) << effect.diagnostics().str();
    EXPECT_TRUE(effect.diagnostics().empty());
    EXPECT_EQ(effect->path, "t.effect.yaml");
    EXPECT_EQ(effect->kind, EffectKind::Surface);
    ASSERT_TRUE(effect->hasStage(Stage::Vertex));
    EXPECT_EQ(effect->stages[0]->path, "shaders/engine/fullscreen.vert");
    EXPECT_EQ(effect->stages[0]->pos.str(), "t.effect.yaml:3:11");
    EXPECT_FALSE(effect->tessellated());
    EXPECT_EQ(effect->patchVertices, 0);
}

TEST(EffectParser, UnknownKeySuggestsTheNearest) {
    const auto d = errorsOf(kBase + "paramters: {}\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:5:1: error: unknown key 'paramters' in effect (did you mean 'parameters'?)");
}

TEST(EffectParser, UnknownKeyWithoutACloseMatchListsTheKeys) {
    const auto d = errorsOf(kBase + "colour_grading: 1\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d),
              "t.effect.yaml:5:1: error: unknown key 'colour_grading' in effect (expected one of: schema, extends, abstract, kind, "
              "animated, description, stages, patch_vertices, defines, state, parameters, passes, axes, variant_budget, tests)");
}

TEST(EffectParser, WrongTypeNamesWhatWasFound) {
    const auto d = errorsOf(kBase + "patch_vertices: four\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:5:17: error: expected an integer, found 'four'");
}

TEST(EffectParser, WrongTypeOfAWholeNode) {
    const auto d = errorsOf(kBase + "animated: [true]\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:5:11: error: expected true or false, found a list");
}

TEST(EffectParser, PatchVerticesOutOfRange) {
    const auto d = errorsOf(kBase + "patch_vertices: 99\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:5:17: error: patch_vertices must be between 1 and 32");
}

TEST(EffectParser, DefaultOutsideItsRange) {
    const auto d = errorsOf(kBase + "parameters:\n  gain: {type: float, default: 2, range: [0, 1]}\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:6:32: error: default value 2.000000 of 'gain' is outside its range [0.000000, 1.000000]");
}

TEST(EffectParser, InvertedRange) {
    const auto d = errorsOf(kBase + "parameters:\n  gain: {type: float, range: [1, 0]}\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:6:30: error: range minimum is larger than its maximum");
}

TEST(EffectParser, UnknownEnumValueListsTheChoices) {
    const auto d = errorsOf(kBase + "state: {blend: addd}\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d),
              "t.effect.yaml:5:16: error: unknown blend mode 'addd' (expected: off, alpha, add, multiply, premultiplied)");
}

TEST(EffectParser, UnknownParameterType) {
    const auto d = errorsOf(kBase + "parameters:\n  gain: {type: flaot}\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d),
              "t.effect.yaml:6:16: error: unknown parameter type 'flaot' (expected: float, int, bool, vec2, vec3, vec4, color, "
              "mat4, texture2d, texture_cube)");
}

TEST(EffectParser, MissingSchemaKey) {
    const auto d = errorsOf(kBase.substr(kBase.find('\n') + 1));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:1:1: error: missing 'schema: effect/1' (every file names its schema version)");
}

TEST(EffectParser, UnsupportedSchemaVersion) {
    const auto d = errorsOf("schema: effect/7\n" + kBase.substr(kBase.find('\n') + 1));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:1:9: error: unsupported schema version 'effect/7' (this build reads effect/1 to effect/1)");
}

TEST(EffectParser, SchemaOfAnotherKind) {
    const auto d = errorsOf("schema: material/1\n" + kBase.substr(kBase.find('\n') + 1));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:1:9: error: expected 'schema: effect/1', found 'material/1'");
}

TEST(EffectParser, MissingRequiredStages) {
    const auto d = errorsOf("schema: effect/1\nkind: post\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:1:1: error: effect is missing the required key 'stages'");
}

TEST(EffectParser, UnknownStageKey) {
    const auto d = errorsOf("schema: effect/1\nstages: {vertexx: a.vert, fragment: a.frag}\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:2:10: error: unknown key 'vertexx' in stages (did you mean 'vertex'?)");
}

TEST(EffectParser, DefineOnAFloatParameter) {
    const auto d = errorsOf(kBase + "parameters:\n  gain: {type: float, define: GAIN}\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:6:31: error: only bool and int parameters can map to a define");
}

TEST(EffectParser, DefineOnBoolAndIntParametersIsAllowed) {
    auto effect = readEffect(document("t.effect.yaml", kBase + "parameters:\n  a: {type: bool, define: USE_A}\n  b: {type: int, define: MODE, default: 2}\n"));
    ASSERT_TRUE(effect) << effect.diagnostics().str();
    ASSERT_EQ(effect->parameters.size(), 2u);
    EXPECT_EQ(effect->parameters[0].define, "USE_A");
    EXPECT_EQ(effect->parameters[1].define, "MODE");
    EXPECT_EQ(effect->parameters[1].defaultValue, std::vector<float>{2.0f});
}

TEST(EffectParser, UnknownParameterKey) {
    const auto d = errorsOf(kBase + "parameters:\n  gain: {type: float, defualt: 1}\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:6:23: error: unknown key 'defualt' in parameter 'gain' (did you mean 'default'?)");
}

TEST(EffectParser, ParameterWithoutType) {
    const auto d = errorsOf(kBase + "parameters:\n  gain: {default: 1}\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:6:9: error: parameter 'gain' is missing the required key 'type'");
}

TEST(EffectParser, DefaultWithTheWrongNumberOfComponents) {
    const auto d = errorsOf(kBase + "parameters:\n  tint: {type: color, default: [1, 0]}\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:6:32: error: expected a list of 3 numbers, found a list of 2");
}

TEST(EffectParser, ReservedAndInvalidDefineNames) {
    const auto d = errorsOf(kBase + "defines:\n  TESSERA_X: 1\n  2FAST: 1\n");
    ASSERT_EQ(d.size(), 2u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "t.effect.yaml:6:3: error: define names starting with TESSERA_ are reserved for the engine");
    EXPECT_EQ(d.items()[1].str(), "t.effect.yaml:7:3: error: define name '2FAST' is not a GLSL identifier");
}

TEST(EffectParser, ForwardPassCannotBeDisabled) {
    const auto d = errorsOf(kBase + "passes: {forward: false}\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:5:19: error: the forward pass cannot be disabled");
}

TEST(EffectParser, UnknownPassSuggestsTheNearest) {
    const auto d = errorsOf(kBase + "passes:\n  shadow_cub: false\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:6:3: error: unknown key 'shadow_cub' in passes (did you mean 'shadow_cube'?)");
}

TEST(EffectParser, RootMustBeAMapping) {
    const auto d = errorsOf("- vertex\n- fragment\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:1:1: error: effect must be a mapping of keys to values, found a list");
}

TEST(EffectParser, CollectsAllDiagnosticsOfAFile) {
    const auto d = errorsOf(kBase + "patch_vertices: four\nstate: {blend: addd}\nparamters: {}\n");
    ASSERT_EQ(d.size(), 3u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "t.effect.yaml:5:17: error: expected an integer, found 'four'");
    EXPECT_EQ(d.items()[1].str(),
              "t.effect.yaml:6:16: error: unknown blend mode 'addd' (expected: off, alpha, add, multiply, premultiplied)");
    EXPECT_EQ(d.items()[2].str(), "t.effect.yaml:7:1: error: unknown key 'paramters' in effect (did you mean 'parameters'?)");
}

TEST(EffectParser, CollectsDiagnosticsAcrossParameters) {
    const auto d = errorsOf(kBase + "parameters:\n  a: {type: float, default: x}\n  b: {type: vec9}\n  c: {type: bool, default: 2}\n");
    ASSERT_EQ(d.size(), 3u) << d.str();
    EXPECT_EQ(d.items()[0].pos.line, 6);
    EXPECT_EQ(d.items()[1].pos.line, 7);
    EXPECT_EQ(d.items()[2].str(), "t.effect.yaml:8:28: error: expected true or false, found '2'");
}

TEST(EffectParser, TessellationDefaultsToQuads) {
    auto effect = readEffect(document("t.effect.yaml", kBase + "  tess_control: a.tesc\n  tess_evaluation: a.tese\n"));
    ASSERT_TRUE(effect) << effect.diagnostics().str();
    EXPECT_TRUE(effect->tessellated());
    EXPECT_EQ(effect->patchVertices, 4);
}

// validate: references and stage combinations, against a root made for the test.
class ValidateEffect : public ::testing::Test {
protected:
    void SetUp() override {
        mRoot = test::freshTempFolder("tessera_effect_tests");
        test::writeFile(mRoot / "shaders/a.vert", "void main() {}\n");
        test::writeFile(mRoot / "shaders/a.frag", "void main() {}\n");
    }
    Diagnostics validate(const std::string& text) {
        Diagnostics d;
        auto effect = readEffect(document("t.effect.yaml", text));
        if (!effect) {
            ADD_FAILURE() << effect.diagnostics().str();
            return d;
        }
        checkEffectFiles(*effect, asset::AssetRoots(mRoot.string()), d);
        return d;
    }
    std::filesystem::path mRoot;
};

TEST_F(ValidateEffect, ExistingStagesPass) {
    EXPECT_TRUE(validate("schema: effect/1\nstages: {vertex: shaders/a.vert, fragment: shaders/a.frag}\n").empty());
}

TEST_F(ValidateEffect, MissingStageFile) {
    const auto d = validate("schema: effect/1\nstages:\n  vertex: shaders/a.vert\n  fragment: shaders/missing.frag\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:4:13: error: shader file 'shaders/missing.frag' does not exist");
}

TEST_F(ValidateEffect, MissingStageFileOfAPassOverride) {
    const auto d = validate("schema: effect/1\nstages: {vertex: shaders/a.vert, fragment: shaders/a.frag}\n"
                            "passes:\n  shadow:\n    stages: {vertex: shaders/shadow.vert}\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:5:22: error: shader file 'shaders/shadow.vert' does not exist");
}

// Stage combinations are validation's (pure: no files), so these need no roots.
Diagnostics validated(const std::string& text, const Capabilities& caps = {}) {
    auto parsed = parseEffect(document("t.effect.yaml", text));
    if (!parsed) return parsed.diagnostics();
    EffectDesc e = parsed.take();
    applyEffectDefaults(e);
    Diagnostics d;
    validateEffect(e, caps, d);
    return d;
}

TEST(ValidateEffectPure, MissingFragmentAndUnpairedTessellation) {
    const auto d = validated("schema: effect/1\nstages: {vertex: shaders/a.vert, tess_control: shaders/a.vert}\n");
    ASSERT_EQ(d.size(), 2u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "t.effect.yaml:1:1: error: effect has no fragment stage (stages.fragment)");
    EXPECT_EQ(d.items()[1].str(), "t.effect.yaml:1:1: error: tess_control and tess_evaluation stages must be given together");
}

TEST(ValidateEffectPure, ComputeExcludesOtherStages) {
    const auto d = validated("schema: effect/1\nstages:\n  compute: shaders/a.vert\n  vertex: shaders/a.vert\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:4:11: error: a compute effect cannot also have a vertex stage");
}

TEST_F(ValidateEffect, MissingDefaultTexture) {
    const auto d = validate("schema: effect/1\nstages: {vertex: shaders/a.vert, fragment: shaders/a.frag}\n"
                            "parameters:\n  albedo: {type: texture2d, default: textures/none.png}\n  mask: {type: texture2d, default: black}\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d),
              "t.effect.yaml:4:3: error: default texture 'textures/none.png' of 'albedo' does not exist (builtins: white, black, flat_normal)");
}

TEST_F(ValidateEffect, LoadEffectOfAMissingFile) {
    const auto d = failureOf(loadEffect("data/effects/none.effect.yaml", asset::AssetRoots(mRoot.string())));
    EXPECT_EQ(firstError(d), "data/effects/none.effect.yaml: error: cannot read this descriptor: it does not exist");
}

}  // namespace
}  // namespace tessera::describe

namespace tessera::describe {
namespace {

TEST(EffectParser, EngineBindingsAreDeclaredPerParameter) {
    auto e = readEffect(test::document("t.effect.yaml", kBase + "parameters:\n  focus: {type: float, default: 1, bind: camera.focus_distance}\n"
                                                                 "  albedo: {type: texture2d, bind: model.base_color_map}\n"));
    ASSERT_TRUE(e) << e.diagnostics().str();
    EXPECT_EQ(e->parameters[0].bind, EngineBinding::CameraFocusDistance);
    EXPECT_EQ(e->parameters[1].bind, EngineBinding::ModelBaseColorMap);
    EXPECT_EQ(std::string(engineBindingKey(EngineBinding::ModelHasRoughnessMap)), "model.has_roughness_map");
}

TEST(EffectParser, EngineBindingErrors) {
    EXPECT_EQ(firstError(errorsOf(kBase + "parameters:\n  focus: {type: vec2, bind: camera.focus_distance}\n")),
              "t.effect.yaml:6:29: error: 'camera.focus_distance' fills a float parameter, not a vec2 one");
    EXPECT_EQ(firstError(errorsOf(kBase + "parameters:\n  focus: {type: float, bind: camera.focus_distanse}\n")),
              "t.effect.yaml:6:30: error: unknown engine binding 'camera.focus_distanse' (expected: none, camera.focus_distance, "
              "camera.focus_range, camera.coc_scale, model.base_color_map, model.has_base_color_map, model.normal_map, model.has_normal_map, "
              "model.occlusion_map, model.has_occlusion_map, model.roughness_map, model.has_roughness_map)");
}

// `ignored_when`: a value the shader skips while a map replaces it; the gate must be another bool parameter.
TEST(EffectParser, IgnoredWhenNamesAnotherBoolParameter) {
    auto effect = readEffect(document("t.effect.yaml", kBase +
                                                           "parameters:\n"
                                                           "  useRoughnessMap: {type: bool, default: false}\n"
                                                           "  smoothness: {type: float, default: 0.5, ignored_when: useRoughnessMap}\n"));
    ASSERT_TRUE(effect) << effect.diagnostics().str();
    EXPECT_EQ(effect->parameter("smoothness")->ignoredWhen, "useRoughnessMap");
    EXPECT_TRUE(effect->parameter("useRoughnessMap")->ignoredWhen.empty());
    const auto d = errorsOf(kBase +
                            "parameters:\n"
                            "  level: {type: float, default: 0.5}\n"
                            "  smoothness: {type: float, default: 0.5, ignored_when: level}\n");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "t.effect.yaml:7:57: error: ignored_when of 'smoothness' names 'level', which is not another bool parameter of this effect");
}

}  // namespace
}  // namespace tessera::describe
