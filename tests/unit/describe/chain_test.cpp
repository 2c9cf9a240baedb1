// The description chain as separate steps: parse reads what is written (no ranges, no defaults), the defaults
// fill what is not, validation is pure (no files, the device's capabilities as a value) and resolves every
// pass variant, and files are checked as a step of their own. Materials and pipeline values are checked
// against an effect's description, with nothing compiled.
#include <filesystem>

#include <gtest/gtest.h>

#include "descriptor_test_support.hpp"
#include "tessera/describe/effect_parser.hpp"
#include "tessera/describe/material_desc.hpp"

namespace tessera::describe {
namespace {

using test::document;
using test::firstError;

const std::string kHeader = "schema: effect/1\nstages: {vertex: shaders/none.vert, fragment: shaders/none.frag}\n";

EffectDesc parsed(const std::string& text) {
    auto e = parseEffect(document("c.effect.yaml", text));
    if (!e) {
        ADD_FAILURE() << e.diagnostics().str();
        return {};
    }
    return e.take();
}

TEST(DescriptionChain, ParseReadsOnlyWhatIsWrittenAndChecksNoRanges) {
    EffectDesc e = parsed("schema: effect/1\nstages: {vertex: a.vert, tess_control: a.tesc, tess_evaluation: a.tese, fragment: a.frag}\n"
                          "parameters:\n  gain: {type: float, default: 7, range: [0, 1]}\n  m: {type: mat4}\n  map: {type: texture_cube}\n");
    EXPECT_EQ(e.patchVertices, 0);                   // not written
    EXPECT_EQ(e.parameters[0].defaultValue, std::vector<float>{7.0f});  // out of range, but parsing does not judge
    EXPECT_TRUE(e.parameters[1].defaultValue.empty());
    EXPECT_TRUE(e.parameters[2].texture.empty());
    EXPECT_EQ(e.parameters[2].sampler.wrap, Wrap::Repeat);

    applyEffectDefaults(e);
    EXPECT_EQ(e.patchVertices, 4);  // tessellated: quads
    ASSERT_EQ(e.parameters[1].defaultValue.size(), 16u);
    EXPECT_EQ(e.parameters[1].defaultValue[0], 1.0f);  // identity
    EXPECT_EQ(e.parameters[1].defaultValue[1], 0.0f);
    EXPECT_EQ(e.parameters[1].defaultValue[15], 1.0f);
    EXPECT_EQ(e.parameters[2].texture, "white");
    EXPECT_EQ(e.parameters[2].sampler.wrap, Wrap::Clamp);  // cube faces never repeat

    Diagnostics d;
    validateEffect(e, {}, d);
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(firstError(d), "c.effect.yaml:4:32: error: default value 7.000000 of 'gain' is outside its range [0.000000, 1.000000]");
}

// Issue #20: a wavelength of 0 (a division by zero in the shader) turned the ocean black with no message; a
// range per component says which element and component is wrong. Unused (all-zero) array slots are not checked.
TEST(DescriptionChain, ARangePerComponentChecksEveryElementGiven) {
    auto effect = readEffect(document("fx.effect.yaml", kHeader + R"(parameters:
  waves: {type: vec4, array: 4, default: [[1, 0, 0.5, 10]], range: [[-10, 10], [-10, 10], [0, 5], [0.01, 1000]]}
)"));
    ASSERT_TRUE(effect) << effect.diagnostics().str();
    const ParameterDesc& waves = effect->parameters[0];
    EXPECT_EQ(waves.componentRanges.size(), 4u);
    EXPECT_EQ(waves.rangeMin, -10.0f);
    EXPECT_EQ(waves.rangeMax, 1000.0f);
    Diagnostics fine;
    validateEffect(*effect, {}, fine);
    EXPECT_TRUE(fine.empty()) << "the three padded slots are unused: " << fine.str();

    auto material = parseMaterial(document("m.material.yaml", "schema: material/1\neffect: fx.effect.yaml\nparameters:\n"
                                                              "  waves:\n    - [1, 0, 0.5, 10]\n    - [0.5, 1, 0.2, 0]\n"),
                                  *effect);
    ASSERT_TRUE(material) << material.diagnostics().str();
    Diagnostics d;
    validateMaterial(*material, *effect, {}, d);
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "m.material.yaml:5:5: error: value 0.000000 of 'waves' (element 1, component 3) is outside its range "
                                  "[0.010000, 1000.000000] (see fx.effect.yaml:4:3)");

    // A default outside its component's range, and the wrong number of pairs.
    Diagnostics bad;
    validateEffect(parsed(kHeader + "parameters:\n  v: {type: vec2, default: [0.5, 3], range: [[0, 1], [0, 2]]}\n"), {}, bad);
    ASSERT_EQ(bad.size(), 1u) << bad.str();
    EXPECT_EQ(firstError(bad), "c.effect.yaml:4:28: error: default value 3.000000 of 'v' (component 1) is outside its range [0.000000, 2.000000]");
    auto pairs = parseEffect(document("c.effect.yaml", kHeader + "parameters:\n  v: {type: vec2, range: [[0, 1], [0, 2], [0, 3]]}\n"));
    EXPECT_EQ(firstError(test::failureOf(pairs)),
              "c.effect.yaml:4:26: error: a range per component needs 2 [low, high] pairs for a vec2, found 3");
}

TEST(DescriptionChain, APassStateIsWrittenOverTheEffectsState) {
    EffectDesc e = parsed(kHeader + "state: {blend: alpha, depth_write: false}\npasses:\n  forward:\n    state: {cull: none}\n");
    ASSERT_TRUE(e.passes[0] && e.passes[0]->stateWritten);
    EXPECT_FALSE(e.passes[0]->state.has_value());  // resolved by the defaults, not by the parser
    applyEffectDefaults(e);
    EXPECT_EQ(e.state.blend, BlendMode::Alpha);
    EXPECT_FALSE(e.state.depthWrite);
    EXPECT_EQ(e.state.cull, CullMode::Back);
    ASSERT_TRUE(e.passes[0]->state);
    EXPECT_EQ(e.passes[0]->state->cull, CullMode::None);
    EXPECT_EQ(e.passes[0]->state->blend, BlendMode::Alpha);  // kept from the effect
    EXPECT_FALSE(e.passes[0]->state->depthWrite);
}

TEST(DescriptionChain, ValidationTakesTheDevicesCapabilitiesAsAValue) {
    const std::string text = "schema: effect/1\nstages: {vertex: a.vert, tess_control: a.tesc, tess_evaluation: a.tese, fragment: a.frag}\n"
                             "patch_vertices: 20\nparameters:\n  a: {type: texture2d}\n  b: {type: texture2d}\n  c: {type: texture2d}\n";
    EXPECT_TRUE(readEffect(document("c.effect.yaml", text))) << "GL 4.5's guaranteed limits allow 20 control points and 3 textures";
    Capabilities small;
    small.maxPatchVertices = 16;
    small.maxCombinedTextureUnits = 10;  // 3 declared and the engine's 8 do not fit
    const Diagnostics d = test::failureOf(readEffect(document("c.effect.yaml", text), small));
    ASSERT_EQ(d.size(), 2u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "c.effect.yaml:3:17: error: patch_vertices must be between 1 and 16");
    EXPECT_EQ(d.items()[1].str(), "c.effect.yaml:1:1: error: the effect declares 3 textures; with the engine's 8 a draw binds at most 10");
}

TEST(DescriptionChain, ValidationReadsNoFilesAndTheFileCheckIsItsOwnStep) {
    // The stage files do not exist: reading the description is still fine, the file check is not.
    auto e = readEffect(document("c.effect.yaml", kHeader + "parameters:\n  map: {type: texture2d, default: textures/none.png}\n"));
    ASSERT_TRUE(e) << e.diagnostics().str();
    Diagnostics d;
    checkEffectFiles(*e, asset::AssetRoots(std::filesystem::temp_directory_path().string()), d);
    ASSERT_EQ(d.size(), 3u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "c.effect.yaml:2:18: error: shader file 'shaders/none.vert' does not exist");
    EXPECT_EQ(d.items()[1].str(), "c.effect.yaml:2:47: error: shader file 'shaders/none.frag' does not exist");
}

TEST(DescriptionChain, MaterialValuesAreCheckedAgainstTheEffectsDescription) {
    auto effect = readEffect(document("fx.effect.yaml", kHeader + R"(axes:
  QUALITY: {type: int, range: [0, 2]}
parameters:
  quality: {type: int, default: 1, define: QUALITY}
  gain: {type: float, default: 0.5, range: [0, 1]}
)"));
    ASSERT_TRUE(effect) << effect.diagnostics().str();
    // Parsing types the values; validation judges them.
    const std::string text = "schema: material/1\neffect: fx.effect.yaml\nparameters:\n  quality: 5\n  gain: 2\n";
    auto material = parseMaterial(document("m.material.yaml", text), *effect);
    ASSERT_TRUE(material) << material.diagnostics().str();
    Diagnostics d;
    validateMaterial(*material, *effect, {}, d);
    ASSERT_EQ(d.size(), 2u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "m.material.yaml:4:12: error: value 5 of 'quality' is not a value of axis 'QUALITY' (see fx.effect.yaml:4:3)");
    EXPECT_EQ(d.items()[1].str(), "m.material.yaml:5:9: error: value 2.000000 of 'gain' is outside its range [0.000000, 1.000000] (see fx.effect.yaml:7:3)");

    // The defaults: one value per parameter, the material's where given.
    auto fine = parseMaterial(document("m.material.yaml", "schema: material/1\neffect: fx.effect.yaml\nparameters:\n  gain: 0.25\n"), *effect);
    ASSERT_TRUE(fine);
    const std::vector<MaterialValue> values = materialValues(*fine, *effect);
    ASSERT_EQ(values.size(), 2u);
    EXPECT_EQ(values[0].values, std::vector<float>{1.0f});
    EXPECT_EQ(values[1].values, std::vector<float>{0.25f});
}

TEST(DescriptionChain, PipelineValuesAreCheckedAgainstTheEffectsDescription) {
    auto effect = readEffect(document("fx.effect.yaml", kHeader + "parameters:\n  threshold: {type: float, default: 1, range: [0, 4]}\n"));
    ASSERT_TRUE(effect);
    const std::vector<MaterialValue> values{{"treshold", {"p.pipeline.yaml", 7, 9}, {1.0f}, {}, {}},
                                            {"threshold", {"p.pipeline.yaml", 8, 9}, {1.0f, 2.0f}, {}, {}}};
    Diagnostics d;
    validateMaterialValues(values, *effect, "fx.effect.yaml", d);
    ASSERT_EQ(d.size(), 2u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "p.pipeline.yaml:7:9: error: effect 'fx.effect.yaml' has no parameter 'treshold' (did you mean 'threshold'?) (see fx.effect.yaml:1:1)");
    EXPECT_EQ(d.items()[1].str(), "p.pipeline.yaml:8:9: error: parameter 'threshold' takes 1 number(s)");
}

// Every material the project ships goes through the whole chain with no GL context and nothing compiled.
TEST(DescriptionChain, EveryShippedMaterialLoadsWithoutAContext) {
    const asset::AssetRoots roots{std::filesystem::current_path().string()};
    int checked = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator("data/materials")) {
        if (!entry.is_regular_file()) continue;
        const std::string path = entry.path().generic_string();
        auto loaded = loadMaterial(path, roots, {});
        EXPECT_TRUE(loaded) << path << "\n" << loaded.diagnostics().str();
        if (loaded && !loaded->material.abstract) {
            EXPECT_FALSE(loaded->effect.parameters.empty()) << path;
        }
        ++checked;
    }
    EXPECT_GE(checked, 5);
}

}  // namespace
}  // namespace tessera::describe
