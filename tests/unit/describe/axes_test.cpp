// Permutation axes, the variant budget and descriptor tests as parsed from descriptors (no GL). Compiling
// within and beyond the budget is tested in tests/gl/descriptor_tests_test.cpp.
#include <gtest/gtest.h>

#include "descriptor_test_support.hpp"
#include "tessera/describe/effect_parser.hpp"
#include "tessera/describe/material_desc.hpp"

namespace tessera::describe {
namespace {

using test::document;

const char* const kAxes = R"(schema: effect/1
stages: {vertex: a.vert, fragment: a.frag}
parameters:
  smooth: {type: bool, default: true, define: SMOOTH}
axes:
  SMOOTH: {type: bool}
  QUALITY: {type: enum, values: [low, medium, high], default: medium}
  TAPS: {type: int, range: [2, 3]}
variant_budget: 12
)";

std::string text(const std::vector<Define>& defines) {
    std::string out;
    for (const Define& d : defines) out += (out.empty() ? "" : " ") + d.name + "=" + d.value;
    return out;
}

TEST(Axes, ParseAndEnumerateFromTheDefaults) {
    auto effect = readEffect(document("a.effect.yaml", kAxes));
    ASSERT_TRUE(effect) << effect.diagnostics().str();
    EXPECT_TRUE(effect.diagnostics().empty()) << effect.diagnostics().str();
    ASSERT_EQ(effect->axes.size(), 3u);
    EXPECT_EQ(effect->axes[1].values, (std::vector<std::string>{"low", "medium", "high"}));
    EXPECT_EQ(effect->axes[1].defaultIndex, 1u);
    EXPECT_EQ(effect->axes[2].values, (std::vector<std::string>{"2", "3"}));
    EXPECT_EQ(effect->variantBudget, 12);
    EXPECT_EQ(axisPermutationCount(*effect), 12u);
    const auto all = axisPermutations(*effect, 100);
    ASSERT_EQ(all.size(), 12u);
    EXPECT_EQ(text(all[0]), "SMOOTH=0 QUALITY=1 TAPS=2");  // the defaults first
    EXPECT_EQ(text(all[1]), "SMOOTH=1 QUALITY=1 TAPS=2");
    EXPECT_EQ(text(all[2]), "SMOOTH=0 QUALITY=2 TAPS=2");
    EXPECT_EQ(text(all[11]), "SMOOTH=1 QUALITY=0 TAPS=3");
    std::set<std::string> distinct;
    for (const auto& p : all) distinct.insert(text(p));
    EXPECT_EQ(distinct.size(), 12u);
    EXPECT_EQ(axisPermutations(*effect, 5).size(), 5u);
    EXPECT_EQ(text(axisConstants(*effect)), "QUALITY_LOW=0 QUALITY_MEDIUM=1 QUALITY_HIGH=2");
    // Every pass variant sees the constants, so `#if QUALITY == QUALITY_HIGH` compiles in each.
    auto variant = resolveVariant(*effect, PassKind::Shadow);
    ASSERT_TRUE(variant);
    EXPECT_NE(text(variant->defines).find("QUALITY_HIGH=2"), std::string::npos);
}

TEST(Axes, BudgetSmallerThanThePermutationsWarns) {
    std::string source = kAxes;
    source.replace(source.find("variant_budget: 12"), 18, "variant_budget: 4");
    auto effect = readEffect(document("a.effect.yaml", source));
    ASSERT_TRUE(effect) << effect.diagnostics().str();
    ASSERT_EQ(effect.diagnostics().size(), 1u);
    EXPECT_EQ(effect.diagnostics().items()[0].str(),
              "a.effect.yaml:9:17: warning: the axes make 12 permutations but variant_budget is 4: only the first 4 can be compiled, "
              "tested and validated");
}

TEST(Axes, Mistakes) {
    auto fails = [](const std::string& axes) {
        return test::firstError(test::failureOf(readEffect(document("a.effect.yaml", "schema: effect/1\nstages: {vertex: a.vert, fragment: a.frag}\n" + axes))));
    };
    EXPECT_EQ(fails("axes: {Q: {type: enum, values: [low, low]}}\n"), "a.effect.yaml:3:38: error: enum value 'low' is listed twice");
    EXPECT_EQ(fails("axes: {Q: {type: enum, values: [a], default: b}}\n"), "a.effect.yaml:3:46: error: default 'b' of axis 'Q' is not one of its values (a)");
    EXPECT_EQ(fails("axes: {Q: {type: int, range: [0, 40]}}\n"), "a.effect.yaml:3:30: error: an int axis covers 1 to 16 values (range [low, high] with low <= high)");
    EXPECT_EQ(fails("axes: {TESSERA_Q: {type: bool}}\n"), "a.effect.yaml:3:8: error: axis names starting with TESSERA_ are reserved for the engine");
    EXPECT_EQ(fails("defines: {Q: 1}\naxes: {Q: {type: bool}}\n"), "a.effect.yaml:3:11: error: 'Q' is both a define and an axis; an axis already defines it");
    EXPECT_EQ(fails("parameters: {q: {type: bool, define: Q}}\naxes: {Q: {type: int, range: [0, 1]}}\n"),
              "a.effect.yaml:3:14: error: parameter 'q' (bool) maps to axis 'Q' of another type (see a.effect.yaml:4:8)");
    EXPECT_EQ(fails("parameters: {q: {type: int, default: 5, define: Q}}\naxes: {Q: {type: int, range: [0, 1]}}\n"),
              "a.effect.yaml:3:14: error: default of 'q' is outside the values of axis 'Q' (see a.effect.yaml:4:8)");
}

TEST(Axes, MaterialsChooseAxisValues) {
    auto effect = readEffect(document("a.effect.yaml", kAxes));
    ASSERT_TRUE(effect);
    auto material = readMaterial(document("m.material.yaml", "schema: material/1\neffect: a.effect.yaml\naxes: {QUALITY: high, TAPS: 3}\n"), *effect);
    ASSERT_TRUE(material) << material.diagnostics().str();
    EXPECT_EQ(text(material->switches), "QUALITY=2 TAPS=3");
    auto wrong = readMaterial(document("m.material.yaml", "schema: material/1\neffect: a.effect.yaml\naxes: {QUALITY: ultra, QUALTY: low}\n"), *effect);
    const Diagnostics d = test::failureOf(wrong);
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d.items()[0].str(), "m.material.yaml:3:17: error: axis 'QUALITY' has no value 'ultra' (expected: low, medium, high) (see a.effect.yaml:7:3)");
    EXPECT_EQ(d.items()[1].str(), "m.material.yaml:3:24: error: effect 'a.effect.yaml' has no axis 'QUALTY' (did you mean 'QUALITY'?) (see a.effect.yaml:1:1)");
}

TEST(DescriptorTests, Parse) {
    auto effect = readEffect(document("a.effect.yaml", R"(schema: effect/1
stages: {vertex: a.vert, fragment: a.frag}
parameters: {gain: {type: float}, tint: {type: color}, map: {type: texture2d}}
tests:
  - name: ball
    mesh: {type: sphere, radius: 1}
    camera: {position: [0, 0, 3]}
    parameters: {gain: 0.5, tint: [1, 0, 0], map: "data/x.png"}
    size: [32, 48]
    tolerance: 2
  - {name: cube, mesh: box, expect: tests/golden/descriptors/custom.png}
)"));
    ASSERT_TRUE(effect) << effect.diagnostics().str();
    ASSERT_EQ(effect->tests.size(), 2u);
    const DescriptorTest& ball = effect->tests[0];
    EXPECT_EQ(ball.name, "ball");
    EXPECT_EQ(ball.mesh, R"({"type": "sphere", "radius": 1})");
    EXPECT_EQ(ball.camera, R"({"position": [0, 0, 3]})");
    EXPECT_EQ(ball.parameters, R"({"gain": 0.5, "tint": [1, 0, 0], "map": "data/x.png"})");
    EXPECT_EQ(ball.width, 32);
    EXPECT_EQ(ball.height, 48);
    EXPECT_EQ(ball.tolerance, 2);
    EXPECT_EQ(effect->tests[1].mesh, R"("box")");
    EXPECT_EQ(effect->tests[1].tolerance, 3);
    EXPECT_EQ(effect->tests[1].expected, "tests/golden/descriptors/custom.png");
    auto typo = readEffect(document("a.effect.yaml", "schema: effect/1\nstages: {vertex: a.vert, fragment: a.frag}\n"
                                                      "parameters: {gain: {type: float}}\ntests:\n  - {name: a, mesh: box, parameters: {gian: 1}}\n"));
    EXPECT_EQ(test::firstError(test::failureOf(typo)),
              "a.effect.yaml:5:39: error: test 'a' sets 'gian', which is not a parameter of this effect (did you mean 'gain'?)");
    auto twice = readEffect(document("a.effect.yaml", "schema: effect/1\nstages: {vertex: a.vert, fragment: a.frag}\ntests:\n  - {name: a, mesh: box}\n  - {name: a, mesh: box}\n"));
    EXPECT_EQ(test::firstError(test::failureOf(twice)), "a.effect.yaml:5:5: error: test 'a' is declared twice");
}

}  // namespace
}  // namespace tessera::describe
