// Material descriptors: values typed by the effect's declarations, each error at its own position.
#include <filesystem>

#include <gtest/gtest.h>

#include "descriptor_test_support.hpp"
#include "tessera/describe/effect_parser.hpp"
#include "tessera/describe/material_desc.hpp"

namespace tessera::describe {
namespace {

using test::document;
using test::failureOf;
using test::firstError;

// Parameter keys on lines 4 to 8, column 3.
const char* const kEffect = R"(schema: effect/1
stages: {vertex: a.vert, fragment: a.frag}
parameters:
  smoothness: {type: float, default: 0.5, range: [0, 1]}
  tint: {type: color, default: [1, 1, 1]}
  useMap: {type: bool}
  count: {type: int, default: 1, range: [1, 8]}
  albedo: {type: texture2d}
)";

class MaterialTest : public ::testing::Test {
protected:
    void SetUp() override {
        auto effect = readEffect(document("fx.effect.yaml", kEffect));
        ASSERT_TRUE(effect) << effect.diagnostics().str();
        mEffect = effect.take();
    }
    Result<MaterialDesc> parse(const std::string& parameters) {
        return readMaterial(document("m.material.yaml", "schema: material/1\neffect: fx.effect.yaml\n" + parameters), mEffect);
    }
    EffectDesc mEffect;
};

TEST_F(MaterialTest, ValuesAreTypedByTheEffect) {
    auto m = parse("parameters:\n  smoothness: 0.75\n  tint: [0.5, 0.25, 0]\n  useMap: true\n  count: 3\n  albedo: t/a.png\n");
    ASSERT_TRUE(m) << m.diagnostics().str();
    EXPECT_EQ(m->effect, "fx.effect.yaml");
    EXPECT_EQ(m->effectPos.str(), "m.material.yaml:2:9");
    ASSERT_EQ(m->values.size(), 5u);
    EXPECT_EQ(m->values[0].name, "smoothness");
    EXPECT_EQ(m->values[0].pos.str(), "m.material.yaml:4:3");
    EXPECT_EQ(m->values[0].values, std::vector<float>{0.75f});
    EXPECT_EQ(m->values[1].values, (std::vector<float>{0.5f, 0.25f, 0.0f}));
    EXPECT_EQ(m->values[2].values, std::vector<float>{1.0f});
    EXPECT_EQ(m->values[3].values, std::vector<float>{3.0f});
    EXPECT_EQ(m->values[4].texture, "t/a.png");
    EXPECT_TRUE(m->values[4].values.empty());
}

TEST_F(MaterialTest, UnknownParameterSuggestsTheNearest) {
    const auto d = failureOf(parse("parameters:\n  smoothnes: 0.5\n"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d),
              "m.material.yaml:4:3: error: effect 'fx.effect.yaml' has no parameter 'smoothnes' (did you mean 'smoothness'?) "
              "(see fx.effect.yaml:1:1)");
}

TEST_F(MaterialTest, UnknownParameterWithoutACloseMatch) {
    const auto d = failureOf(parse("parameters:\n  wobble: 1\n"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d.items()[0].message, "effect 'fx.effect.yaml' has no parameter 'wobble'");
}

TEST_F(MaterialTest, ValueOutOfRangePointsAtTheValueAndTheDeclaration) {
    const auto d = failureOf(parse("parameters:\n  smoothness: 1.5\n"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d),
              "m.material.yaml:4:15: error: value 1.500000 of 'smoothness' is outside its range [0.000000, 1.000000] "
              "(see fx.effect.yaml:4:3)");
}

TEST_F(MaterialTest, IntegerOutOfRange) {
    const auto d = failureOf(parse("parameters: {count: 9}\n"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d.items()[0].pos.str(), "m.material.yaml:3:21");
    EXPECT_EQ(d.items()[0].message, "value 9.000000 of 'count' is outside its range [1.000000, 8.000000]");
}

TEST_F(MaterialTest, WrongTypesAreAllReported) {
    const auto d = failureOf(parse("parameters:\n  useMap: 3\n  tint: [1, 0]\n  count: 2.5\n"));
    ASSERT_EQ(d.size(), 3u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "m.material.yaml:4:11: error: expected true or false, found '3'");
    EXPECT_EQ(d.items()[1].str(), "m.material.yaml:5:9: error: expected a list of 3 numbers, found a list of 2");
    EXPECT_EQ(d.items()[2].str(), "m.material.yaml:6:10: error: expected an integer, found '2.5'");
}

TEST_F(MaterialTest, UnknownTopLevelKey) {
    const auto d = failureOf(parse("paramters: {}\n"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "m.material.yaml:3:1: error: unknown key 'paramters' in material (did you mean 'parameters'?)");
}

TEST(MaterialHeader, MissingEffectAndSchema) {
    const auto d = failureOf(parseMaterialHeader(document("m.material.yaml", "description: nothing\n")));
    ASSERT_EQ(d.size(), 2u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "m.material.yaml:1:1: error: missing 'schema: material/1' (every file names its schema version)");
    EXPECT_EQ(d.items()[1].str(), "m.material.yaml:1:1: error: material is missing the required key 'effect'");
}

TEST(MaterialHeader, WrongSchemaVersion) {
    const auto d = failureOf(parseMaterialHeader(document("m.material.yaml", "schema: material/2\neffect: x\n")));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d),
              "m.material.yaml:1:9: error: unsupported schema version 'material/2' (this build reads material/1 to material/1)");
}

TEST(MaterialFiles, ShippedMaterialsParseAgainstTheirEffects) {
    const asset::AssetRoots roots(std::filesystem::current_path().string());
    for (const std::string path : {"data/materials/red_plastic.material.yaml", "data/materials/first_ground.material.yaml"}) {
        SCOPED_TRACE(path);
        auto root = loadDocument(roots.resolve(path), path);
        ASSERT_TRUE(root) << root.diagnostics().str();
        auto header = parseMaterialHeader(*root);
        ASSERT_TRUE(header) << header.diagnostics().str();
        auto effect = loadEffect(header->effect, roots);
        ASSERT_TRUE(effect) << effect.diagnostics().str();
        auto material = readMaterial(*root, *effect);
        ASSERT_TRUE(material) << material.diagnostics().str();
        EXPECT_FALSE(material->values.empty());
    }
}

}  // namespace
}  // namespace tessera::describe
