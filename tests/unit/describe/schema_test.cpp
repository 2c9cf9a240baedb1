// The published JSON Schemas (schemas/) against the engine's loaders: every shipped file passes both, and on
// a corpus of good and bad files (tests/data/schema/) both accept or both reject, at the same positions.
// Also the validator itself, and the JSON form of diagnostics that tools/validate --json prints.
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "descriptor_test_support.hpp"
#include "tessera/describe/effect_parser.hpp"
#include "tessera/describe/json_schema.hpp"
#include "validation.hpp"

namespace tessera::describe {

namespace {

namespace fs = std::filesystem;

asset::AssetRoots projectRoots() { return asset::AssetRoots(fs::current_path().string()); }

std::vector<std::string> descriptorsUnder(const std::string& folder) {
    std::vector<std::string> out;
    for (const auto& entry : fs::recursive_directory_iterator(projectRoots().resolve(folder)))
        if (entry.is_regular_file() && tools::kindOf(entry.path().string()) != tools::FileKind::Unknown)
            out.push_back(fs::relative(entry.path(), projectRoots().root()).string());
    std::sort(out.begin(), out.end());
    return out;
}

std::set<std::string> errorPositions(const Diagnostics& d) {
    std::set<std::string> out;
    for (const Diagnostic& item : d.items())
        if (item.severity == Severity::Error) out.insert(SourcePos{item.pos.file, item.pos.line, item.pos.column, {}}.str());
    return out;
}

TEST(Schemas, EverySchemaUsesOnlySupportedKeywords) {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(projectRoots().resolve("schemas"))) {
        if (entry.path().extension() != ".json") continue;
        auto schema = JsonSchema::load(entry.path().string(), entry.path().filename().string());
        EXPECT_TRUE(schema) << schema.diagnostics().str();
        ++count;
    }
    EXPECT_EQ(count, 5);  // effect (and its v0), material, pipeline, scene
}

TEST(Schemas, EveryShippedFileValidatesAgainstItsSchemaAndLoads) {
    const auto files = descriptorsUnder("data");
    EXPECT_GE(files.size(), 20u);
    for (const std::string& file : files) {
        const Diagnostics schema = tools::checkAgainstSchema(file, projectRoots());
        EXPECT_TRUE(schema.empty()) << file << ":\n" << schema.str();
        const Diagnostics loader = tools::describeFile(file, projectRoots()).diagnostics;
        EXPECT_FALSE(loader.hasErrors()) << file << ":\n" << loader.str();
    }
}

// `validate model.gltf`: a model is a kind of its own, checked by the importer (no descriptor schema).
TEST(Schemas, ModelsAreCheckedByTheImporter) {
    EXPECT_EQ(tools::kindOf("a/b.glb"), tools::FileKind::Model);
    EXPECT_EQ(tools::kindOf("a/b.GLTF"), tools::FileKind::Model);
    EXPECT_EQ(tools::kindOf("a/b.obj"), tools::FileKind::Model);
    EXPECT_TRUE(tools::checkAgainstSchema("data/models/lantern.gltf", projectRoots()).empty());
    const Diagnostics shear = tools::describeFile("tests/data/fuzz/gltf/case19_shear_matrix.gltf", projectRoots()).diagnostics;
    EXPECT_TRUE(shear.hasErrors());
    EXPECT_TRUE(shear.contains("has a 'matrix' that shears")) << shear.str();
    const Diagnostics fine = tools::describeFile("data/models/lantern.gltf", projectRoots()).diagnostics;
    EXPECT_FALSE(fine.hasErrors()) << fine.str();
}

TEST(Schemas, GoodCorpusPassesSchemaAndLoader) {
    const auto files = descriptorsUnder("tests/data/schema/good");
    EXPECT_GE(files.size(), 8u);
    for (const std::string& file : files) {
        const Diagnostics schema = tools::checkAgainstSchema(file, projectRoots());
        EXPECT_TRUE(schema.empty()) << file << ":\n" << schema.str();
        const Diagnostics loader = tools::describeFile(file, projectRoots()).diagnostics;
        EXPECT_FALSE(loader.hasErrors()) << file << ":\n" << loader.str();
    }
}

TEST(Schemas, BadCorpusIsRejectedByBothAtTheSamePositions) {
    const auto files = descriptorsUnder("tests/data/schema/bad");
    EXPECT_GE(files.size(), 20u);
    for (const std::string& file : files) {
        const Diagnostics schema = tools::checkAgainstSchema(file, projectRoots());
        const Diagnostics loader = tools::describeFile(file, projectRoots()).diagnostics;
        EXPECT_TRUE(schema.hasErrors()) << file << ": the schema accepts it";
        EXPECT_TRUE(loader.hasErrors()) << file << ": the loader accepts it";
        EXPECT_EQ(errorPositions(schema), errorPositions(loader)) << file << "\nschema:\n" << schema.str() << "loader:\n" << loader.str();
    }
}

TEST(Schemas, LegacyVersionHasItsOwnSchema) {
    const std::string file = "tests/data/schema/good/legacy.effect.yaml";
    auto current = JsonSchema::load(projectRoots().resolve("schemas/effect.schema.json"));
    ASSERT_TRUE(current);
    auto document = loadDocument(projectRoots().resolve(file), file);
    ASSERT_TRUE(document);
    Diagnostics d;
    current->validate(*document, d);  // the effect/1 schema refuses the old spelling...
    EXPECT_TRUE(d.contains("legacy.effect.yaml:1:9: error: expected 'effect/1', found 'effect/0'")) << d.str();
    EXPECT_TRUE(d.contains("legacy.effect.yaml:4:1: error: unknown key 'shaders'")) << d.str();
    EXPECT_TRUE(tools::checkAgainstSchema(file, projectRoots()).empty());  // ...the file's own version accepts it
    EXPECT_EQ(schemaFileFor("s", "effect/0", 1), (fs::path("s") / "effect.v0.schema.json").string());
    EXPECT_EQ(schemaFileFor("s", "effect/1", 1), (fs::path("s") / "effect.schema.json").string());
    EXPECT_EQ(schemaFileFor("s", "effect/x", 1), "");
}

JsonSchema schemaOf(const std::string& json) {
    auto schema = JsonSchema::fromDocument(test::document("s.schema.json", json));
    EXPECT_TRUE(schema) << schema.diagnostics().str();
    return schema ? schema.take() : JsonSchema::fromDocument(test::document("t.json", "true")).take();
}

std::string errorsOf(const JsonSchema& schema, const std::string& yaml) {
    Diagnostics d;
    schema.validate(test::document("v.yaml", yaml), d);
    return d.str();
}

TEST(JsonSchemaValidator, TypesOfYamlScalars) {
    const JsonSchema s = schemaOf(R"({"type": "object", "properties": {
        "n": {"type": "number"}, "i": {"type": "integer"}, "b": {"type": "boolean"}, "s": {"type": "string"}}})");
    EXPECT_EQ(errorsOf(s, "n: 1.5\ni: 3\nb: yes\ns: text\n"), "");
    EXPECT_EQ(errorsOf(s, "s: '12'\n"), "");  // quoted: always a string
    EXPECT_EQ(errorsOf(s, "n: '1.5'\n"), "v.yaml:1:4: error: expected number, found '1.5'\n");
    EXPECT_EQ(errorsOf(s, "i: 1.5\n"), "v.yaml:1:4: error: expected integer, found '1.5'\n");
    EXPECT_EQ(errorsOf(s, "s: 12\n"), "v.yaml:1:4: error: expected string, found '12'\n");
    EXPECT_EQ(errorsOf(s, "b: [1]\n"), "v.yaml:1:4: error: expected boolean, found a list\n");
}

TEST(JsonSchemaValidator, ObjectsArraysAndReferences) {
    const JsonSchema s = schemaOf(R"({"$defs": {"v2": {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2}},
        "type": "object", "required": ["size"], "additionalProperties": false,
        "properties": {"size": {"$ref": "#/$defs/v2"}, "mode": {"enum": ["fast", "slow"]}, "count": {"type": "integer", "minimum": 1, "maximum": 4}},
        "patternProperties": {"^x-": {"type": "string"}}})");
    EXPECT_EQ(errorsOf(s, "size: [1, 2]\nmode: fast\nx-note: hi\n"), "");
    EXPECT_EQ(errorsOf(s, "mode: fast\n"), "v.yaml:1:1: error: missing the required key 'size'\n");
    EXPECT_EQ(errorsOf(s, "size: [1, 2]\nmod: fast\n"), "v.yaml:2:1: error: unknown key 'mod' (did you mean 'mode'?)\n");
    EXPECT_EQ(errorsOf(s, "size: [1]\n"), "v.yaml:1:7: error: expected at least 2 items, found 1\n");
    EXPECT_EQ(errorsOf(s, "size: [1, a]\n"), "v.yaml:1:11: error: expected number, found 'a'\n");
    EXPECT_EQ(errorsOf(s, "size: [1, 2]\nmode: medium\n"), "v.yaml:2:7: error: unknown value 'medium' (expected: fast, slow)\n");
    EXPECT_EQ(errorsOf(s, "size: [1, 2]\ncount: 9\n"), "v.yaml:2:8: error: 9 is above the maximum 4\n");
}

TEST(JsonSchemaValidator, CombinationsReportTheClosestAlternative) {
    const JsonSchema s = schemaOf(R"({"type": "object", "properties": {
        "shadow": {"anyOf": [{"type": "boolean"}, {"type": "object", "properties": {"size": {"type": "integer"}}, "additionalProperties": false}]},
        "one": {"oneOf": [{"type": "number"}, {"type": "integer"}]},
        "kind": {"type": "string"}},
        "if": {"properties": {"kind": {"const": "enum"}}, "required": ["kind"]}, "then": {"required": ["values"]}})");
    EXPECT_EQ(errorsOf(s, "shadow: false\n"), "");
    EXPECT_EQ(errorsOf(s, "shadow: {size: 2}\n"), "");
    EXPECT_EQ(errorsOf(s, "shadow: {sise: 2}\n"), "v.yaml:1:10: error: unknown key 'sise' (did you mean 'size'?)\n");
    EXPECT_EQ(errorsOf(s, "one: 1.5\n"), "");
    EXPECT_EQ(errorsOf(s, "one: 2\n"), "v.yaml:1:6: error: the value fits more than one of the allowed forms\n");
    EXPECT_EQ(errorsOf(s, "kind: enum\n"), "v.yaml:1:1: error: missing the required key 'values'\n");
    EXPECT_EQ(errorsOf(s, "kind: bool\n"), "");
}

TEST(JsonSchemaValidator, UnsupportedKeywordsAndDanglingReferencesAreSchemaErrors) {
    auto unsupported = JsonSchema::fromDocument(test::document("s.json", R"({"type": "object", "propertyNames": {"maxLength": 3}})"));
    EXPECT_EQ(test::firstError(test::failureOf(unsupported)), "s.json:1:20: error: schema keyword 'propertyNames' is not supported by this validator");
    auto dangling = JsonSchema::fromDocument(test::document("s.json", R"({"$ref": "#/$defs/missing"})"));
    EXPECT_EQ(test::firstError(test::failureOf(dangling)), "s.json:1:10: error: unresolved $ref '#/$defs/missing'");
}

TEST(DiagnosticJson, CarriesInheritedFromPositions) {
    const auto roots = projectRoots();
    const Diagnostics d = tools::describeFile("tests/data/schema/inherit/child.material.yaml", roots).diagnostics;
    ASSERT_TRUE(d.hasErrors()) << d.str();
    const Diagnostic& first = d.items().front();
    EXPECT_EQ(first.str(),
              "tests/data/schema/inherit/child.material.yaml:4:15: error: value 2.000000 of 'smoothness' is outside its range "
              "[0.000000, 1.000000] (inherited from tests/data/schema/inherit/base.material.yaml:5:3) (see data/effects/lit.effect.yaml:15:3)");
    const nlohmann::json j = tools::toJson(first);
    EXPECT_EQ(j["file"], "tests/data/schema/inherit/child.material.yaml");
    EXPECT_EQ(j["line"], 4);
    EXPECT_EQ(j["column"], 15);
    EXPECT_EQ(j["severity"], "error");
    ASSERT_EQ(j["inherited_from"].size(), 1u);
    EXPECT_EQ(j["inherited_from"][0]["file"], "tests/data/schema/inherit/base.material.yaml");
    EXPECT_EQ(j["inherited_from"][0]["line"], 5);
    EXPECT_EQ(j["inherited_from"][0]["column"], 3);
    ASSERT_EQ(j["related"].size(), 1u);
    EXPECT_EQ(j["related"][0]["file"], "data/effects/lit.effect.yaml");
}

TEST(DiagnosticJson, CombinedReportKeepsSchemaOnlyFindings) {
    Diagnostics schema, loader;
    schema.error({"a.yaml", 1, 1}, "missing the required key 'x'");
    schema.error({"a.yaml", 3, 5}, "expected number, found 'y'");
    loader.error({"a.yaml", 1, 1}, "effect is missing the required key 'x'");
    const Diagnostics combined = tools::combineDiagnostics(schema, loader);
    ASSERT_EQ(combined.size(), 2u);
    EXPECT_EQ(combined.items()[0].str(), "a.yaml:1:1: error: effect is missing the required key 'x'");
    EXPECT_EQ(combined.items()[1].str(), "a.yaml:3:5: error: schema: expected number, found 'y'");
}

}  // namespace
}  // namespace tessera::describe
