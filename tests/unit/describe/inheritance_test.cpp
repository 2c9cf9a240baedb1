// `extends:` chains and schema migrations: merge rules, provenance in diagnostics, cycles, depth, abstract
// bases, the shipped stone material, and the effect/0 -> effect/1 migration.
#include <filesystem>

#include <gtest/gtest.h>

#include "descriptor_test_support.hpp"
#include "tessera/describe/document_resolve.hpp"
#include "tessera/describe/effect_parser.hpp"
#include "tessera/describe/material_desc.hpp"

namespace tessera::describe {
namespace {

namespace fs = std::filesystem;
using test::writeFile;

// A project root of its own with empty shader files, so effects validate without the real shaders.
class Inheritance : public ::testing::Test {
protected:
    void SetUp() override {
        mRoot = test::freshTempFolder("inheritance");
        for (const char* s : {"shaders/a.vert", "shaders/a.frag", "shaders/b.frag", "shaders/shadow.frag", "shaders/old.vert"})
            writeFile(mRoot / s, "void main() {}\n");
    }
    [[nodiscard]] asset::AssetRoots roots() const { return asset::AssetRoots(mRoot.string()); }
    void write(const std::string& path, const std::string& text) const { writeFile(mRoot / path, text); }
    [[nodiscard]] Result<EffectDesc> load(const std::string& path) const { return loadEffect(path, roots()); }

    fs::path mRoot;
};

const char* const kBase = R"(schema: effect/1
stages: {vertex: shaders/a.vert, fragment: shaders/a.frag}
defines: {QUALITY: 1, FAST: 0}
state: {cull: back, depth_test: less, blend: off}
parameters:
  gain: {type: float, default: 0.5, range: [0, 1], description: "how much"}
  tint: {type: color, default: [1, 1, 1]}
passes:
  shadow: {defines: {SOFT: 1}}
tests:
  - {name: base_only, mesh: sphere}
)";

TEST_F(Inheritance, ChildOverridesByNameAndKeepsTheRest) {
    write("data/base.effect.yaml", kBase);
    write("data/child.effect.yaml", R"(schema: effect/1
extends: base.effect.yaml
stages: {fragment: shaders/b.frag}
defines: {FAST: 1, EXTRA: 2}
state: {cull: none}
parameters:
  gain: {default: 0.75}
  glow: {type: float, default: 2.0}
passes:
  shadow: {stages: {fragment: shaders/shadow.frag}}
)");
    auto effect = load("data/child.effect.yaml");
    ASSERT_TRUE(effect) << effect.diagnostics().str();
    EXPECT_EQ(effect->stages[static_cast<std::size_t>(Stage::Vertex)]->path, "shaders/a.vert");    // inherited
    EXPECT_EQ(effect->stages[static_cast<std::size_t>(Stage::Fragment)]->path, "shaders/b.frag");  // overridden
    EXPECT_EQ(effect->stages[static_cast<std::size_t>(Stage::Vertex)]->pos.file, "data/base.effect.yaml");
    ASSERT_EQ(effect->defines.size(), 3u);
    EXPECT_EQ(effect->defines[0].name + "=" + effect->defines[0].value, "QUALITY=1");
    EXPECT_EQ(effect->defines[1].name + "=" + effect->defines[1].value, "FAST=1");
    EXPECT_EQ(effect->defines[2].name + "=" + effect->defines[2].value, "EXTRA=2");
    EXPECT_EQ(effect->state.cull, describe::CullMode::None);        // the child's key
    EXPECT_EQ(effect->state.depthTest, describe::DepthTest::Less);  // the base's keys
    // Parameters: base order first, a partial override keeps type, range and description.
    ASSERT_EQ(effect->parameters.size(), 3u);
    const ParameterDesc& gain = effect->parameters[0];
    EXPECT_EQ(gain.name, "gain");
    EXPECT_EQ(gain.type, ParamType::Float);
    EXPECT_EQ(gain.defaultValue, std::vector<float>{0.75f});
    EXPECT_TRUE(gain.hasRange);
    EXPECT_EQ(gain.description, "how much");
    EXPECT_EQ(gain.pos.str(), "data/child.effect.yaml:7:3");
    ASSERT_EQ(gain.pos.inheritedFrom.size(), 1u);
    EXPECT_EQ(gain.pos.inheritedFrom[0].str(), "data/base.effect.yaml:6:3");
    EXPECT_EQ(effect->parameters[1].name, "tint");
    EXPECT_EQ(effect->parameters[2].name, "glow");
    // A pass merges by key too: the base's defines stay beside the child's stage.
    const auto& shadow = effect->passes[static_cast<std::size_t>(PassKind::Shadow)];
    ASSERT_TRUE(shadow.has_value());
    EXPECT_EQ(shadow->stages[static_cast<std::size_t>(Stage::Fragment)]->path, "shaders/shadow.frag");
    ASSERT_EQ(shadow->defines.size(), 1u);
    EXPECT_EQ(shadow->defines[0].name, "SOFT");
    // Tests describe one file's renders: never inherited.
    EXPECT_TRUE(effect->tests.empty());
    EXPECT_EQ(effect->files.size(), 2u);
}

TEST_F(Inheritance, ErrorAboutAnOverrideNamesTheBase) {
    write("data/base.effect.yaml", kBase);
    write("data/child.effect.yaml", "schema: effect/1\nextends: base.effect.yaml\nparameters:\n  gain:\n    default: 1.5\n");
    const Diagnostics d = test::failureOf(load("data/child.effect.yaml"));
    EXPECT_EQ(test::firstError(d),
              "data/child.effect.yaml:5:14: error: default value 1.500000 of 'gain' is outside its range [0.000000, 1.000000] "
              "(inherited from data/base.effect.yaml:6:3)");
}

TEST_F(Inheritance, ErrorInAWhollyInheritedValuePointsIntoTheBase) {
    write("data/base.effect.yaml", "schema: effect/1\nabstract: true\nstate: {cull: sideways}\n");
    write("data/child.effect.yaml", "schema: effect/1\nextends: base.effect.yaml\nstages: {vertex: shaders/a.vert, fragment: shaders/a.frag}\n");
    const Diagnostics d = test::failureOf(load("data/child.effect.yaml"));
    EXPECT_EQ(test::firstError(d), "data/base.effect.yaml:3:15: error: unknown cull mode 'sideways' (expected: none, back, front)");
}

TEST_F(Inheritance, MultiLevelProvenanceListsEveryBase) {
    write("data/a.effect.yaml", kBase);
    write("data/b.effect.yaml", "schema: effect/1\nextends: a.effect.yaml\nparameters:\n  gain: {range: [0, 2]}\n");
    write("data/c.effect.yaml", "schema: effect/1\nextends: b.effect.yaml\nparameters:\n  gain: {default: 3}\n");
    const Diagnostics d = test::failureOf(load("data/c.effect.yaml"));
    EXPECT_EQ(test::firstError(d),
              "data/c.effect.yaml:4:19: error: default value 3.000000 of 'gain' is outside its range [0.000000, 2.000000] "
              "(inherited from data/b.effect.yaml:4:3, from data/a.effect.yaml:6:3)");
}

TEST_F(Inheritance, CycleIsAnErrorNamingTheChain) {
    write("data/a.effect.yaml", "schema: effect/1\nextends: b.effect.yaml\n");
    write("data/b.effect.yaml", "schema: effect/1\nextends: a.effect.yaml\n");
    const Diagnostics d = test::failureOf(load("data/a.effect.yaml"));
    EXPECT_EQ(test::firstError(d),
              "data/b.effect.yaml:2:10: error: inheritance cycle: data/a.effect.yaml -> data/b.effect.yaml -> data/a.effect.yaml");
    EXPECT_TRUE(d.contains("note: while loading 'data/b.effect.yaml', the base of 'data/a.effect.yaml'"));
}

TEST_F(Inheritance, SelfExtensionIsACycle) {
    write("data/a.effect.yaml", "schema: effect/1\nextends: a.effect.yaml\n");
    EXPECT_EQ(test::firstError(test::failureOf(load("data/a.effect.yaml"))),
              "data/a.effect.yaml:2:10: error: inheritance cycle: data/a.effect.yaml -> data/a.effect.yaml");
}

TEST_F(Inheritance, DepthIsLimited) {
    write("data/e0.effect.yaml", kBase);
    for (int i = 1; i <= kMaxInheritanceDepth + 1; ++i)
        write("data/e" + std::to_string(i) + ".effect.yaml", "schema: effect/1\nextends: e" + std::to_string(i - 1) + ".effect.yaml\n");
    EXPECT_TRUE(load("data/e" + std::to_string(kMaxInheritanceDepth) + ".effect.yaml"));  // exactly the limit loads
    const Diagnostics d = test::failureOf(load("data/e" + std::to_string(kMaxInheritanceDepth + 1) + ".effect.yaml"));
    EXPECT_NE(test::firstError(d).find("data/e1.effect.yaml:2:10: error: inheritance chain is deeper than 8 levels: data/e9.effect.yaml -> "),
              std::string::npos)
        << d.str();
}

TEST_F(Inheritance, MissingBaseAndWrongKind) {
    write("data/a.effect.yaml", "schema: effect/1\nextends: nowhere.effect.yaml\n");
    EXPECT_EQ(test::firstError(test::failureOf(load("data/a.effect.yaml"))),
              "data/a.effect.yaml:2:10: error: base effect 'nowhere.effect.yaml' does not exist");
    write("data/m.material.yaml", "schema: material/1\neffect: data/a.effect.yaml\n");
    write("data/b.effect.yaml", "schema: effect/1\nextends: m.material.yaml\n");
    EXPECT_EQ(test::firstError(test::failureOf(load("data/b.effect.yaml"))),
              "data/b.effect.yaml:2:10: error: 'data/m.material.yaml' is not an effect file (its schema is 'material/1')");
}

// Issue #20: a base, a stage or a default texture outside the project is refused where it is named.
TEST_F(Inheritance, FilesOutsideTheProjectAreRefusedWhereTheyAreNamed) {
    const fs::path outside = test::freshTempFolder("inheritance_outside");
    writeFile(outside / "base.effect.yaml", kBase);
    write("data/a.effect.yaml", "schema: effect/1\nextends: " + (outside / "base.effect.yaml").string() + "\n");
    const std::string first = test::firstError(test::failureOf(load("data/a.effect.yaml")));
    EXPECT_EQ(first.rfind("data/a.effect.yaml:2:10: error: base effect '" + (outside / "base.effect.yaml").string() + "' is outside the asset roots", 0), 0u) << first;
    write("data/b.effect.yaml", "schema: effect/1\nextends: ../../../../../../../../../etc/passwd\n");
    EXPECT_NE(test::firstError(test::failureOf(load("data/b.effect.yaml"))).find("is outside the asset roots"), std::string::npos);
    // Stages and default textures, checked as the effect loads.
    write("data/c.effect.yaml", "schema: effect/1\nstages: {vertex: shaders/a.vert, fragment: /etc/passwd}\n"
                                "parameters:\n  map: {type: texture2d, default: ../outside.png}\n");
    const Diagnostics d = test::failureOf(load("data/c.effect.yaml"));
    ASSERT_EQ(d.size(), 2u) << d.str();
    EXPECT_EQ(d.items()[0].pos.str(), "data/c.effect.yaml:2:44");
    EXPECT_NE(d.items()[0].message.find("shader file '/etc/passwd' is outside the asset roots"), std::string::npos) << d.str();
    EXPECT_EQ(d.items()[1].pos.str(), "data/c.effect.yaml:4:3");
    EXPECT_NE(d.items()[1].message.find("default texture of 'map' '../outside.png' is outside the asset roots"), std::string::npos) << d.str();
    // Allowing the folder on purpose makes the base load.
    write("data/d.effect.yaml", "schema: effect/1\nextends: " + (outside / "base.effect.yaml").string() + "\n");
    asset::AssetRoots allowed = roots();
    allowed.allow(outside.string());
    auto d2 = loadEffect("data/d.effect.yaml", allowed);
    EXPECT_TRUE(d2) << d2.diagnostics().str();
}

TEST_F(Inheritance, AbstractBaseValidatesWithoutStagesAndIsNotInherited) {
    write("data/base.effect.yaml", "schema: effect/1\nabstract: true\nstate: {cull: front}\nparameters:\n  gain: {type: float}\n");
    auto base = load("data/base.effect.yaml");
    ASSERT_TRUE(base) << base.diagnostics().str();
    EXPECT_TRUE(base->abstract);
    write("data/child.effect.yaml", "schema: effect/1\nextends: base.effect.yaml\nstages: {vertex: shaders/a.vert, fragment: shaders/a.frag}\n");
    auto child = load("data/child.effect.yaml");
    ASSERT_TRUE(child) << child.diagnostics().str();
    EXPECT_FALSE(child->abstract);
    EXPECT_EQ(child->state.cull, describe::CullMode::Front);
    // A concrete effect still needs its stages.
    write("data/bare.effect.yaml", "schema: effect/1\nextends: base.effect.yaml\n");
    EXPECT_EQ(test::firstError(test::failureOf(load("data/bare.effect.yaml"))),
              "data/bare.effect.yaml:1:1: error: effect is missing the required key 'stages' (inherited from data/base.effect.yaml:1:1)");
}

TEST_F(Inheritance, ParseEffectRefusesAnUnresolvedDocument) {
    const Diagnostics d = test::failureOf(readEffect(test::document("x.effect.yaml", "schema: effect/1\nextends: y.effect.yaml\nstages: {}\n")));
    EXPECT_EQ(test::firstError(d), "x.effect.yaml:2:10: error: 'extends' is resolved when the file is loaded (loadEffect), not by parseEffect");
}

TEST(ShippedInheritance, StoneExtendsItsAbstractBaseWithTheSameValuesAsBefore) {
    const asset::AssetRoots roots(fs::current_path().string());
    auto document = loadResolvedDocument(roots.resolve("data/materials/stone.material.yaml"), "data/materials/stone.material.yaml", "material", roots);
    ASSERT_TRUE(document) << document.diagnostics().str();
    EXPECT_EQ(document->chain, (std::vector<std::string>{"data/materials/stone.material.yaml", "data/materials/stone_base.material.yaml"}));
    auto header = parseMaterialHeader(document->root);
    ASSERT_TRUE(header) << header.diagnostics().str();
    EXPECT_FALSE(header->abstract);
    auto fx = loadEffect(header->effect, roots);
    ASSERT_TRUE(fx) << fx.diagnostics().str();
    auto material = readMaterial(document->root, *fx);
    ASSERT_TRUE(material) << material.diagnostics().str();
    // The values stone.material.yaml had before it was split (commit 17f3b4d): the render must not change.
    const std::vector<std::pair<std::string, std::vector<float>>> expected = {
        {"diffuseColor", {1.0f, 0.97f, 0.92f}}, {"specularPower", {12.0f}}, {"smoothness", {0.08f}}, {"useColorMap", {1.0f}},
        {"useNormalMap", {1.0f}},              {"normalStrength", {0.8f}}, {"uvScale", {0.35f}}};
    ASSERT_EQ(material->values.size(), expected.size() + 2);  // + the two textures
    for (const auto& [name, values] : expected) {
        bool found = false;
        for (const MaterialValue& v : material->values)
            if (v.name == name) {
                found = true;
                EXPECT_EQ(v.values, values) << name;
            }
        EXPECT_TRUE(found) << name;
    }
    for (const MaterialValue& v : material->values) {
        if (v.name == "colorMap") {
            EXPECT_EQ(v.texture, "data/textures/stone_color.png");
        }
        if (v.name == "normalMap") {
            EXPECT_EQ(v.texture, "data/textures/stone_normal.png");
        }
    }
    // The base alone is abstract.
    auto base = loadResolvedDocument(roots.resolve("data/materials/stone_base.material.yaml"), "data/materials/stone_base.material.yaml", "material", roots);
    ASSERT_TRUE(base);
    EXPECT_TRUE(parseMaterialHeader(base->root)->abstract);
}

TEST_F(Inheritance, EffectZeroMigratesToEffectOne) {
    write("data/old.effect.yaml", R"(schema: effect/0
shaders: {vs: shaders/old.vert, fs: shaders/a.frag}
parameters:
  gain: {type: float, default: 0.5}
passes:
  shadow: {shaders: {fs: shaders/shadow.frag}}
)");
    auto effect = load("data/old.effect.yaml");
    ASSERT_TRUE(effect) << effect.diagnostics().str();
    const StageRef& vertex = *effect->stages[static_cast<std::size_t>(Stage::Vertex)];
    EXPECT_EQ(vertex.path, "shaders/old.vert");
    EXPECT_EQ(vertex.pos.str(), "data/old.effect.yaml:2:15");  // positions survive the migration
    EXPECT_EQ(effect->stages[static_cast<std::size_t>(Stage::Fragment)]->path, "shaders/a.frag");
    EXPECT_EQ(effect->passes[static_cast<std::size_t>(PassKind::Shadow)]->stages[static_cast<std::size_t>(Stage::Fragment)]->path,
              "shaders/shadow.frag");
    ASSERT_EQ(effect.diagnostics().size(), 1u);
    EXPECT_EQ(effect.diagnostics().items()[0].str(),
              "data/old.effect.yaml:1:9: note: read as effect/1 through the effect/0 migration ('shaders' with vs/tcs/tes/gs/fs/cs keys "
              "became 'stages' with vertex/tess_control/.../compute)");
    // An effect/1 child may extend an effect/0 base: each file is migrated before merging.
    write("data/new.effect.yaml", "schema: effect/1\nextends: old.effect.yaml\nstages: {fragment: shaders/b.frag}\n");
    auto child = load("data/new.effect.yaml");
    ASSERT_TRUE(child) << child.diagnostics().str();
    EXPECT_EQ(child->stages[static_cast<std::size_t>(Stage::Vertex)]->path, "shaders/old.vert");
    EXPECT_EQ(child->stages[static_cast<std::size_t>(Stage::Fragment)]->path, "shaders/b.frag");
}

TEST(Migrations, UnknownOldVersionsAreStillRejected) {
    Node root = test::document("m.material.yaml", "schema: material/0\neffect: x\n");
    Diagnostics d;
    migrateDocument(root, "material", d);
    EXPECT_TRUE(d.empty());
    EXPECT_EQ(root.find("schema")->text(), "material/0");  // no migration registered: the parser reports it
}

TEST(Merge, ScalarsAndListsAreReplacedWholeAndKindChangesWin) {
    const Node base = test::document("b.yaml", "a: [1, 2, 3]\nb: {x: 1}\nc: 5\n");
    const Node child = test::document("c.yaml", "a: [9]\nb: off\nd: 1\n");
    const Node merged = mergeDocuments(base, child);
    EXPECT_EQ(toJsonText(merged), R"({"a": [9], "b": false, "c": 5, "d": 1})");
}

}  // namespace
}  // namespace tessera::describe
