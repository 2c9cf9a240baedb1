// The JSON locator behind positioned glTF messages (engine/asset/src/json_locate.hpp): pointers found in text
// with strings holding brackets, quotes and commas, nesting, whitespace; message subjects parsed.
#include <gtest/gtest.h>

#include "json_locate.hpp"

namespace tessera::asset::detail {
namespace {

TEST(JsonLocate, FindsTheValueAPointerNamesPastStringsAndNesting) {
    const std::string text = "{\n  \"a\": \"x]}\\\",{\",\n  \"nodes\": [\n    {\"name\": \"[0]\", \"children\": [1, 2]},\n    {\"matrix\": [1, 0]},\n"
                             "    7\n  ]\n}";
    int line = 0, column = 0;
    auto at = jsonOffset(text, {"nodes", "1", "matrix"});
    ASSERT_TRUE(at);
    lineAndColumn(text, *at, line, column);
    EXPECT_EQ(line, 5);
    EXPECT_EQ(column, 6) << "at the key";
    at = jsonOffset(text, {"nodes", "2"});
    ASSERT_TRUE(at);
    lineAndColumn(text, *at, line, column);
    EXPECT_EQ(line, 6);
    EXPECT_EQ(column, 5);
    at = jsonOffset(text, {"nodes", "0", "children", "1"});
    ASSERT_TRUE(at);
    EXPECT_EQ(text[*at], '2');
    EXPECT_FALSE(jsonOffset(text, {"nodes", "3"}));
    EXPECT_FALSE(jsonOffset(text, {"meshes"}));
    EXPECT_FALSE(jsonOffset(text, {"a", "0"})) << "a string has no elements";
}

TEST(JsonLocate, MessageSubjectsBecomePointers) {
    EXPECT_EQ(gltfSubject("glTF node 4 has a 'matrix' that shears"), (std::vector<std::string>{"nodes", "4"}));
    EXPECT_EQ(gltfSubject("glTF mesh 0 primitive 2 morph target 1 has ..."), (std::vector<std::string>{"meshes", "0", "primitives", "2", "targets", "1"}));
    EXPECT_EQ(gltfSubject("glTF animation 1 channel 0 (translation) has ..."), (std::vector<std::string>{"animations", "1", "channels", "0"}));
    EXPECT_EQ(gltfSubject("glTF bufferView 3 reads past ..."), (std::vector<std::string>{"bufferViews", "3"}));
    EXPECT_EQ(gltfSubject("glTF KHR_lights_punctual light 2 ..."), (std::vector<std::string>{"extensions", "KHR_lights_punctual", "lights", "2"}));
    EXPECT_EQ(gltfSubject("meshes[0].primitives[1]: 3 of 6 ..."), (std::vector<std::string>{"meshes", "0", "primitives", "1"}));
    EXPECT_TRUE(gltfSubject("glTF JSON nests deeper than 64 levels").empty());
    EXPECT_TRUE(gltfSubject("truncated binary glTF: ...").empty());
}

TEST(JsonLocate, APositionFallsBackToTheDeepestElementTheTextHas) {
    const std::string text = "{\"meshes\": [{\"primitives\": [{\"attributes\": {}}]}]}";
    const SourcePos pos = gltfMessagePosition("m.gltf", text, "glTF mesh 0 primitive 0 morph target 3 has no POSITION");
    EXPECT_EQ(pos.line, 1);
    EXPECT_EQ(pos.column, 29) << "the primitive (its target 3 is not in the text)";
    EXPECT_EQ(gltfMessagePosition("m.gltf", text, "glTF JSON does not parse").line, 0);
}

}  // namespace
}  // namespace tessera::asset::detail
