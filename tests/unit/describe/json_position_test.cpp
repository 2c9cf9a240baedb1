// JSON positions come from our own tracking around nlohmann's SAX parser (document_json.cpp), which
// reports none: keys, values, nested containers, values after numbers (the lexer reads one character past
// a number) and array items, each at its first character.
#include <gtest/gtest.h>

#include "descriptor_test_support.hpp"
#include "tessera/describe/effect_parser.hpp"

namespace tessera::describe {
namespace {

using test::document;
using test::failureOf;
using test::firstError;

// Columns counted by hand (1-based) and written next to each check.
const char* const kEffectJson = R"({
  "schema": "effect/1",
  "stages": {"vertex": "a.vert", "fragment": "a.frag"},
  "patch_vertices": 4,
  "state": {"cull": "back", "polygon_offset": [1.5, 2]},
  "parameters": {
    "x": {"type": "float", "default": 0.5, "range": [0, 1]},
    "on": {"type": "bool", "default": true}
  }
}
)";

std::string at(const Node& n) { return std::to_string(n.pos().line) + ":" + std::to_string(n.pos().column); }

TEST(JsonPositions, RootKeysAndScalarValues) {
    const Node root = document("e.json", kEffectJson);
    ASSERT_TRUE(root.isMap());
    EXPECT_EQ(at(root), "1:1");
    ASSERT_EQ(root.keys().size(), 5u);
    EXPECT_EQ(at(root.keys()[0]), "2:3");   // "schema"
    EXPECT_EQ(at(root.items()[0]), "2:13");  // "effect/1"
    EXPECT_EQ(at(root.keys()[1]), "3:3");   // "stages"
    EXPECT_EQ(at(root.keys()[2]), "4:3");   // "patch_vertices"
    EXPECT_EQ(at(root.items()[2]), "4:21");  // 4
}

TEST(JsonPositions, KeyAfterANumberValue) {
    // The lexer has consumed the ',' after "4" when the number is reported; the next key must not shift.
    const Node root = document("e.json", kEffectJson);
    EXPECT_EQ(at(root.keys()[3]), "5:3");  // "state"
    EXPECT_EQ(at(root.keys()[4]), "6:3");  // "parameters"
}

TEST(JsonPositions, NestedObjectOnOneLine) {
    const Node root = document("e.json", kEffectJson);
    const Node& stages = root.items()[1];
    EXPECT_EQ(at(stages), "3:13");  // '{'
    ASSERT_EQ(stages.size(), 2u);
    EXPECT_EQ(at(stages.keys()[0]), "3:14");   // "vertex"
    EXPECT_EQ(at(stages.items()[0]), "3:24");  // "a.vert"
    EXPECT_EQ(at(stages.keys()[1]), "3:34");   // "fragment"
    EXPECT_EQ(at(stages.items()[1]), "3:46");  // "a.frag"
}

TEST(JsonPositions, ArraysAndTheirItems) {
    const Node root = document("e.json", kEffectJson);
    const Node* offset = root.find("state")->find("polygon_offset");
    ASSERT_NE(offset, nullptr);
    EXPECT_EQ(at(root.keys()[3]), "5:3");
    EXPECT_EQ(at(root.find("state")->keys()[1]), "5:29");  // "polygon_offset"
    EXPECT_EQ(at(*offset), "5:47");                        // '['
    ASSERT_EQ(offset->size(), 2u);
    EXPECT_EQ(at(offset->items()[0]), "5:48");  // 1.5
    EXPECT_EQ(at(offset->items()[1]), "5:53");  // 2, after a number and ", "
}

TEST(JsonPositions, DeeplyNestedValuesAfterNumbersAndArrays) {
    const Node root = document("e.json", kEffectJson);
    const Node& parameters = root.items()[4];
    EXPECT_EQ(at(parameters), "6:17");
    ASSERT_EQ(parameters.size(), 2u);
    const Node& x = parameters.items()[0];
    EXPECT_EQ(at(parameters.keys()[0]), "7:5");  // "x"
    EXPECT_EQ(at(x), "7:10");
    EXPECT_EQ(at(x.keys()[1]), "7:28");          // "default"
    EXPECT_EQ(at(x.items()[1]), "7:39");         // 0.5
    EXPECT_EQ(at(x.keys()[2]), "7:44");          // "range", after the number 0.5
    EXPECT_EQ(at(x.items()[2]), "7:53");         // '['
    EXPECT_EQ(at(x.items()[2].items()[0]), "7:54");
    EXPECT_EQ(at(x.items()[2].items()[1]), "7:57");
    // The line after a '}' that closed an object holding an array.
    EXPECT_EQ(at(parameters.keys()[1]), "8:5");  // "on"
    EXPECT_EQ(at(parameters.items()[1].items()[1]), "8:39");  // true
}

TEST(JsonPositions, CompactTextWithoutSpaces) {
    const Node root = document("c.json", R"({"a":1,"b":[2,{"c":3}],"d":"x","e":[[4],[5]]})");
    EXPECT_EQ(at(root.keys()[0]), "1:2");
    EXPECT_EQ(at(root.items()[0]), "1:6");
    EXPECT_EQ(at(root.keys()[1]), "1:8");
    EXPECT_EQ(at(root.items()[1]), "1:12");
    EXPECT_EQ(at(root.items()[1].items()[0]), "1:13");
    EXPECT_EQ(at(root.items()[1].items()[1]), "1:15");
    EXPECT_EQ(at(root.items()[1].items()[1].items()[0]), "1:20");
    EXPECT_EQ(at(root.keys()[2]), "1:24");
    EXPECT_EQ(at(root.items()[2]), "1:28");
    EXPECT_EQ(at(root.keys()[3]), "1:32");
    const Node& e = root.items()[3];
    EXPECT_EQ(at(e), "1:36");
    EXPECT_EQ(at(e.items()[0]), "1:37");
    EXPECT_EQ(at(e.items()[0].items()[0]), "1:38");
    EXPECT_EQ(at(e.items()[1]), "1:41");
    EXPECT_EQ(at(e.items()[1].items()[0]), "1:42");
}

TEST(JsonPositions, CrlfLineEndings) {
    const Node root = document("w.json", "{\r\n  \"a\": 1,\r\n  \"b\": [true, null]\r\n}\r\n");
    EXPECT_EQ(at(root.keys()[1]), "3:3");
    EXPECT_EQ(at(root.items()[1].items()[1]), "3:15");
}

TEST(JsonPositions, UnknownKeyOfAnEffectAtLine3Column5) {
    const char* text = "{\"schema\": \"effect/1\",\n"
                       " \"stages\": {\"vertex\": \"a.vert\", \"fragment\": \"a.frag\"},\n"
                       "    \"paramters\": {}\n"
                       "}\n";
    const auto d = failureOf(readEffect(document("e.json", text)));
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(firstError(d), "e.json:3:5: error: unknown key 'paramters' in effect (did you mean 'parameters'?)");
}

TEST(JsonPositions, WrongTypeAfterANumberReportsTheValue) {
    const char* text = "{\"schema\": \"effect/1\", \"patch_vertices\": 3, \"animated\": 2, \"stages\": {}}";
    const auto d = failureOf(readEffect(document("e.json", text)));
    // "animated" starts at column 45, its value 2 at 57.
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(firstError(d), "e.json:1:57: error: expected true or false, found '2'");
}

TEST(JsonPositions, QuotedNumberIsNotAnInteger) {
    const char* text = "{\n  \"schema\": \"effect/1\",\n  \"stages\": {},\n  \"patch_vertices\": \"4\"\n}";
    const auto d = failureOf(readEffect(document("e.json", text)));
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(firstError(d), "e.json:4:21: error: expected an integer, found '4'");
}

}  // namespace
}  // namespace tessera::describe
