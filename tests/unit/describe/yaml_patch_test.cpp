// Saving edits into hand-written material files: only the edited values change, everything else (comments,
// alignment, other keys, block sequences, line endings) comes back string for string.
#include <gtest/gtest.h>

#include "descriptor_test_support.hpp"
#include "tessera/describe/effect_parser.hpp"
#include "tessera/describe/material_desc.hpp"
#include "tessera/describe/yaml_patch.hpp"

namespace tessera::describe {
namespace {

using test::document;
using test::failureOf;
using test::firstError;

YamlEdit scalar(std::string key, std::string text) { return {std::move(key), {std::move(text), {}}}; }
YamlEdit array(std::string key, std::vector<std::string> elements) {
    std::string text = "[";
    for (std::size_t i = 0; i < elements.size(); ++i) text += (i ? ", " : "") + elements[i];
    return {std::move(key), {text + "]", std::move(elements)}};
}

std::string patch(const std::string& text, const std::vector<YamlEdit>& edits) {
    auto out = patchYamlSection(text, "parameters", edits, "m.material.yaml");
    EXPECT_TRUE(out.ok()) << out.diagnostics().str();
    return out.ok() ? out.take() : std::string();
}

const char* const kMaterial = R"(# The brick sphere.
schema: material/1
effect: data/effects/lit.effect.yaml
description: Brick - smoothness: high   # not a parameter
parameters:
  # colour first
  diffuseColor:  [1.0, 1.0, 1.0]   # white: the map carries the colour
  specularPower: 24.0
  smoothness:    0.5

  useColorMap: true
  colorMap: data/textures/brick_color.png
# trailing comment of the file
)";

TEST(YamlPatch, OnlyTheEditedValueTextChanges) {
    const std::string out = patch(kMaterial, {scalar("specularPower", "48"), scalar("smoothness", "0.25")});
    EXPECT_EQ(out, R"(# The brick sphere.
schema: material/1
effect: data/effects/lit.effect.yaml
description: Brick - smoothness: high   # not a parameter
parameters:
  # colour first
  diffuseColor:  [1.0, 1.0, 1.0]   # white: the map carries the colour
  specularPower: 48
  smoothness:    0.25

  useColorMap: true
  colorMap: data/textures/brick_color.png
# trailing comment of the file
)");
}

TEST(YamlPatch, TrailingCommentAndAlignmentOfTheEditedLineStay) {
    const std::string out = patch(kMaterial, {scalar("diffuseColor", "[0.5, 0.25, 1]")});
    EXPECT_NE(out.find("\n  diffuseColor:  [0.5, 0.25, 1]   # white: the map carries the colour\n"), std::string::npos) << out;
    EXPECT_EQ(out.size(), std::string(kMaterial).size() - 1);  // "[1.0, 1.0, 1.0]" -> "[0.5, 0.25, 1]"
}

TEST(YamlPatch, NoEditsReturnsTheTextUnchanged) { EXPECT_EQ(patch(kMaterial, {}), kMaterial); }

TEST(YamlPatch, AbsentKeyIsAppendedAtTheEndOfTheSectionBeforeTrailingComments) {
    const std::string out = patch(kMaterial, {scalar("metallic", "0.8")});
    EXPECT_EQ(out, std::string(kMaterial).replace(std::string(kMaterial).find("# trailing"), 0, "  metallic: 0.8\n"));
}

TEST(YamlPatch, AppendedKeyStopsBeforeTheNextTopLevelKey) {
    const std::string text = "parameters:\n    a: 1\n    b: 2\n\n# about c\nafter: x\n";
    EXPECT_EQ(patch(text, {scalar("c", "3"), scalar("a", "10")}), "parameters:\n    a: 10\n    b: 2\n    c: 3\n\n# about c\nafter: x\n");
}

TEST(YamlPatch, MissingSectionIsAppendedAtTheEnd) {
    EXPECT_EQ(patch("schema: material/1\neffect: e.yaml", {scalar("a", "1"), array("w", {"[1, 2]", "[3, 4]"})}),
              "schema: material/1\neffect: e.yaml\nparameters:\n  a: 1\n  w:\n    - [1, 2]\n    - [3, 4]\n");
}

TEST(YamlPatch, EmptyFlowMappingBecomesABlock) {
    EXPECT_EQ(patch("effect: e.yaml\nparameters: {}  # none yet\n", {scalar("a", "1")}), "effect: e.yaml\nparameters:  # none yet\n  a: 1\n");
}

TEST(YamlPatch, FlowMappingSectionIsRefusedWithItsPosition) {
    auto out = patchYamlSection("effect: e.yaml\nparameters: {a: 1}\n", "parameters", {scalar("a", "2")}, "m.material.yaml");
    EXPECT_EQ(firstError(failureOf(out)),
              "m.material.yaml:2:13: error: 'parameters' is a flow mapping; only block mappings (one key per line) are edited");
}

TEST(YamlPatch, TabIndentationIsRefused) {
    auto out = patchYamlSection("parameters:\n\ta: 1\n", "parameters", {scalar("a", "2")}, "m.material.yaml");
    EXPECT_EQ(firstError(failureOf(out)), "m.material.yaml:2:1: error: tab in indentation (YAML indents with spaces)");
}

const char* const kOcean = R"(parameters:
  waves:        # direction xy, amplitude, wavelength
    - [1.0, 0.25, 0.30, 16.0]   # swell
    # the short ones
    - [0.55, 1.0, 0.18, 8.0]
    - [-0.45, 0.9, 0.10, 4.5]
  waveCount: 3
)";

TEST(YamlPatch, BlockSequenceItemsAreRewrittenInPlaceKeepingComments) {
    const std::string out = patch(kOcean, {array("waves", {"[1, 0.25, 0.5, 16]", "[0.55, 1, 0.18, 8]", "[-0.45, 0.9, 0.1, 4.5]"})});
    EXPECT_EQ(out, R"(parameters:
  waves:        # direction xy, amplitude, wavelength
    - [1, 0.25, 0.5, 16]   # swell
    # the short ones
    - [0.55, 1, 0.18, 8]
    - [-0.45, 0.9, 0.1, 4.5]
  waveCount: 3
)");
}

TEST(YamlPatch, BlockSequenceGrowsAndShrinks) {
    EXPECT_EQ(patch(kOcean, {array("waves", {"[1]", "[2]", "[3]", "[4]"})}), R"(parameters:
  waves:        # direction xy, amplitude, wavelength
    - [1]   # swell
    # the short ones
    - [2]
    - [3]
    - [4]
  waveCount: 3
)");
    EXPECT_EQ(patch(kOcean, {array("waves", {"[9]"})}), R"(parameters:
  waves:        # direction xy, amplitude, wavelength
    - [9]   # swell
    # the short ones
  waveCount: 3
)");
}

TEST(YamlPatch, InlineArrayStaysInline) {
    EXPECT_EQ(patch("parameters:\n  waves: [[1, 2], [3, 4]]\n", {array("waves", {"[5, 6]"})}), "parameters:\n  waves: [[5, 6]]\n");
}

TEST(YamlPatch, BlockSequenceReplacedByAnInlineValueWhenTheValueIsNotAnArray) {
    EXPECT_EQ(patch("parameters:\n  tint:\n    - 1\n    - 0\n  b: 2\n", {scalar("tint", "[0, 1]")}), "parameters:\n  tint: [0, 1]\n  b: 2\n");
}

TEST(YamlPatch, NestedKeysAndOtherSectionsWithTheSameNameAreNotTouched) {
    const std::string text = "smoothness: 1\nparameters:\n  sampler:\n    smoothness: 2\n  smoothness: 3\nother:\n  smoothness: 4\n";
    EXPECT_EQ(patch(text, {scalar("smoothness", "5")}), "smoothness: 1\nparameters:\n  sampler:\n    smoothness: 2\n  smoothness: 5\nother:\n  smoothness: 4\n");
}

TEST(YamlPatch, CrlfLineEndingsAndAMissingFinalNewlineAreKept) {
    EXPECT_EQ(patch("parameters:\r\n  a: 1\r\n  b: 2", {scalar("a", "7"), scalar("c", "3")}), "parameters:\r\n  a: 7\r\n  b: 2\r\n  c: 3");
}

TEST(YamlPatch, QuotedValuesWithHashesAreValuesNotComments) {
    EXPECT_EQ(patch("parameters:\n  map: \"a#b.png\" # c\n", {scalar("map", "\"x.png\"")}), "parameters:\n  map: \"x.png\" # c\n");
}

TEST(YamlPatch, NumbersAreShortestRoundTrip) {
    EXPECT_EQ(formatYamlNumber(0.1f), "0.1");
    EXPECT_EQ(formatYamlNumber(24.0f), "24");
    EXPECT_EQ(formatYamlNumber(-0.45f), "-0.45");
    EXPECT_EQ(formatYamlNumber(1e-5f), "1e-05");
}

const char* const kEffect = R"(schema: effect/1
stages: {vertex: a.vert, fragment: a.frag}
parameters:
  smoothness: {type: float, default: 0.5, range: [0, 1]}
  tint: {type: color, default: [1, 1, 1]}
  useMap: {type: bool}
  count: {type: int, default: 1, range: [1, 8]}
  waves: {type: vec4, array: 4}
)";

TEST(YamlPatch, ParameterValuesAreFormattedByType) {
    auto effect = readEffect(document("fx.effect.yaml", kEffect));
    ASSERT_TRUE(effect) << effect.diagnostics().str();
    const auto& p = effect->parameters;
    EXPECT_EQ(formatParameterValue(p[0], {0.25f}).text, "0.25");
    EXPECT_EQ(formatParameterValue(p[1], {1.0f, 0.5f, 0.0f}).text, "[1, 0.5, 0]");
    EXPECT_EQ(formatParameterValue(p[2], {1.0f}).text, "true");
    EXPECT_EQ(formatParameterValue(p[3], {3.0f}).text, "3");
    // Trailing all-zero elements are left out, as the file leaves them out.
    const YamlValue waves = formatParameterValue(p[4], {1, 2, 3, 4, 0, 0, 0, 0, 5, 6, 7, 8, 0, 0, 0, 0});
    EXPECT_EQ(waves.elements, (std::vector<std::string>{"[1, 2, 3, 4]", "[0, 0, 0, 0]", "[5, 6, 7, 8]"}));
    EXPECT_EQ(waves.text, "[[1, 2, 3, 4], [0, 0, 0, 0], [5, 6, 7, 8]]");
}

TEST(YamlPatch, PatchedMaterialReadsBackTheEditedValues) {
    auto effect = readEffect(document("fx.effect.yaml", kEffect));
    ASSERT_TRUE(effect) << effect.diagnostics().str();
    const std::string text = "schema: material/1\neffect: fx.effect.yaml\nparameters:\n  smoothness: 0.5  # half\n  waves:\n    - [1, 1, 1, 1]\n";
    const std::vector<float> waves{1, 2, 3, 4, 5, 6, 7, 8, 0, 0, 0, 0, 0, 0, 0, 0};
    const std::string out = patch(text, {{"smoothness", formatParameterValue(effect->parameters[0], {0.125f})},
                                         {"useMap", formatParameterValue(effect->parameters[2], {1.0f})},
                                         {"waves", formatParameterValue(effect->parameters[4], waves)}});
    auto m = readMaterial(document("m.material.yaml", out), *effect);
    ASSERT_TRUE(m) << m.diagnostics().str() << out;
    ASSERT_EQ(m->values.size(), 3u);
    EXPECT_EQ(m->values[0].values, std::vector<float>{0.125f});
    EXPECT_EQ(m->values[1].values, waves);
    EXPECT_EQ(m->values[2].values, std::vector<float>{1.0f});
}

}  // namespace
}  // namespace tessera::describe
