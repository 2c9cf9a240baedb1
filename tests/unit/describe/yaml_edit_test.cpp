// Structural YAML edits (describe/yaml_edit.hpp): each edit changes only its value's text, in the file's own
// style, and every other byte stays.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tessera/describe/scene_desc.hpp"
#include "tessera/describe/yaml_edit.hpp"

using namespace tessera;
using namespace tessera::describe;

namespace {

const char* kScene = R"(schema: scene/1   # the version
description: >
  A scene with a folded
  description.
camera: {position: [1.0, 2.0, 3.0], target: [0, 0, 0], fov: 50}  # looks at the origin
lights:
  # the sun first
  - name: sun
    type: directional
    power: 2.2   # bright
  - name: lamp
    type: point
    position: [0, 4, 0]
objects:
  - name: floor
    mesh: {box: [10, 0.1, 10]}
    material: data/materials/white.material.yaml

  - name: ball
    mesh: {sphere: {radius: 0.5}}
    material: data/materials/white.material.yaml
    transform: {position: [0, 1, 0]}
tags: [a, b]
)";

YamlEditor open(const std::string& text = kScene) {
    auto editor = YamlEditor::open("scene.yaml", text);
    EXPECT_TRUE(editor) << editor.diagnostics().str();
    return editor.take();
}

// The lines of `after` that are not in `before` at the same place, as a count of changed lines (a line diff
// that assumes no lines moved: insertions shift, so it is used only for in-place edits).
int changedLines(const std::string& before, const std::string& after) {
    std::istringstream a(before), b(after);
    std::string la, lb;
    int changed = 0;
    while (true) {
        const bool ga = static_cast<bool>(std::getline(a, la)), gb = static_cast<bool>(std::getline(b, lb));
        if (!ga && !gb) break;
        if (ga != gb || la != lb) ++changed;
    }
    return changed;
}

std::string scalarAt(const YamlEditor& e, const std::vector<std::string>& keys, int index = -1) {
    const Node* n = &e.root();
    for (const std::string& k : keys) {
        if (!k.empty() && k[0] == '#') n = &n->items()[static_cast<std::size_t>(std::stoi(k.substr(1)))];
        else n = n->find(k);
        if (!n) return "<missing>";
    }
    if (index >= 0) n = &n->items()[static_cast<std::size_t>(index)];
    return n->text();
}

}  // namespace

TEST(YamlEdit, ReplacesAValueInAFlowMappingAndKeepsTheLinesComment) {
    YamlEditor e = open();
    ASSERT_FALSE(e.set("camera.position", "[4, 5.5, 6]").hasErrors());
    EXPECT_NE(e.text().find("camera: {position: [4, 5.5, 6], target: [0, 0, 0], fov: 50}  # looks at the origin\n"), std::string::npos) << e.text();
    EXPECT_EQ(changedLines(kScene, e.text()), 1);
    ASSERT_FALSE(e.set("camera.fov", "35").hasErrors());
    EXPECT_NE(e.text().find("fov: 35}  # looks"), std::string::npos) << e.text();
    EXPECT_EQ(scalarAt(e, {"camera", "position"}, 1), "5.5");
}

TEST(YamlEdit, ReplacesAScalarInABlockMappingOfASequenceItem) {
    YamlEditor e = open();
    ASSERT_FALSE(e.set("lights[0].power", "7.25").hasErrors());
    EXPECT_NE(e.text().find("    power: 7.25   # bright\n"), std::string::npos) << e.text();
    EXPECT_EQ(changedLines(kScene, e.text()), 1);
    ASSERT_FALSE(e.set("lights[1].position", "[1, 2, 3]").hasErrors());
    EXPECT_NE(e.text().find("    position: [1, 2, 3]\nobjects:"), std::string::npos) << e.text();
    ASSERT_FALSE(e.set("lights[1].name", "\"desk lamp\"").hasErrors());
    EXPECT_EQ(scalarAt(e, {"lights", "#1", "name"}), "desk lamp");
    EXPECT_EQ(changedLines(kScene, e.text()), 3);
}

TEST(YamlEdit, InsertsAMissingKeyAtTheMappingsIndentBeforeTheNextItem) {
    YamlEditor e = open();
    // The floor has no transform: `transform: {position: ...}` joins its keys, before the blank line and the ball.
    ASSERT_FALSE(e.set("objects[0].transform.position", "[2, 0, 0]").hasErrors());
    EXPECT_NE(e.text().find("    material: data/materials/white.material.yaml\n    transform: {position: [2, 0, 0]}\n\n  - name: ball"),
              std::string::npos)
        << e.text();
    EXPECT_EQ(scalarAt(e, {"objects", "#0", "transform", "position"}, 0), "2");
    // The ball has a flow transform without a scale: it is added inside the braces.
    ASSERT_FALSE(e.set("objects[1].transform.scale", "[2, 2, 2]").hasErrors());
    EXPECT_NE(e.text().find("transform: {position: [0, 1, 0], scale: [2, 2, 2]}\ntags:"), std::string::npos) << e.text();
    // A top-level key after a sequence whose last line is a flow sequence.
    ASSERT_FALSE(e.set("ambient", "[0.1, 0.1, 0.1]").hasErrors());
    EXPECT_NE(e.text().find("tags: [a, b]\nambient: [0.1, 0.1, 0.1]"), std::string::npos) << e.text();
    EXPECT_NE(e.text().find("schema: scene/1   # the version\ndescription: >\n  A scene with a folded\n  description.\n"), std::string::npos);
}

TEST(YamlEdit, AppendsAndRemovesItemsInTheSequencesOwnStyle) {
    YamlEditor e = open();
    ASSERT_FALSE(e.appendItem("objects", {{"name", "crate"}, {"mesh", "{box: [1, 1, 1]}"}, {"material", "data/materials/wood.material.yaml"}}).hasErrors());
    EXPECT_NE(e.text().find("    transform: {position: [0, 1, 0]}\n  - name: crate\n    mesh: {box: [1, 1, 1]}\n    material: data/materials/wood.material.yaml\ntags:"),
              std::string::npos)
        << e.text();
    ASSERT_EQ(e.root().find("objects")->size(), 3u);
    // Removing the floor takes its lines (not the blank line after it, nor the comment of the lights).
    ASSERT_FALSE(e.removeItem("objects", 0).hasErrors());
    EXPECT_NE(e.text().find("objects:\n\n  - name: ball"), std::string::npos) << e.text();
    EXPECT_EQ(scalarAt(e, {"objects", "#0", "name"}), "ball");
    EXPECT_EQ(scalarAt(e, {"objects", "#1", "name"}), "crate");
    ASSERT_FALSE(e.removeItem("objects", 1).hasErrors());
    ASSERT_FALSE(e.removeItem("objects", 0).hasErrors());
    // The last item gone, the key keeps an empty sequence (a scene without objects still parses as one).
    ASSERT_TRUE(e.root().find("objects")->isSequence());
    EXPECT_EQ(e.root().find("objects")->size(), 0u);
    ASSERT_FALSE(e.appendItem("objects", {{"name", "again"}}).hasErrors());
    EXPECT_EQ(scalarAt(e, {"objects", "#0", "name"}), "again");
    // Flow sequences take flow items.
    ASSERT_FALSE(e.removeItem("tags", 0).hasErrors());
    EXPECT_NE(e.text().find("tags: [b]\n"), std::string::npos) << e.text();
    ASSERT_FALSE(e.appendItem("tags", {{"k", "1"}}).hasErrors());
    EXPECT_NE(e.text().find("tags: [b, {k: 1}]\n"), std::string::npos) << e.text();
    ASSERT_FALSE(e.removeItem("tags", 1).hasErrors());
    EXPECT_NE(e.text().find("tags: [b]\n"), std::string::npos) << e.text();
    // A sequence that does not exist yet starts as a flow one.
    ASSERT_FALSE(e.appendItem("extra", {{"a", "1"}}).hasErrors());
    EXPECT_EQ(scalarAt(e, {"extra", "#0", "a"}), "1");
}

TEST(YamlEdit, RefusesWhatItCannotEditAndKeepsTheText) {
    YamlEditor e = open();
    const std::string before = e.text();
    Diagnostics d = e.set("lights[5].power", "1");
    EXPECT_TRUE(d.contains("has 2 items, no item 5")) << d.str();
    d = e.set("lights[0]", "{}");
    EXPECT_TRUE(d.contains("block mapping")) << d.str();
    d = e.set("camera.position", "[1, 2");  // would not parse
    EXPECT_TRUE(d.contains("would not parse")) << d.str();
    d = e.set("lights.power", "1");
    EXPECT_TRUE(d.contains("'lights' is not a mapping")) << d.str();
    d = e.set("objects[0", "1");
    EXPECT_TRUE(d.contains("'[' without ']'")) << d.str();
    d = e.removeItem("objects", 7);
    EXPECT_TRUE(d.contains("no such item")) << d.str();
    EXPECT_EQ(e.text(), before);
}

TEST(YamlEdit, EditsOfTheTempleSceneReadBackAsTheSceneWithOnlyThoseLinesChanged) {
    std::ifstream in("data/scenes/temple.scene.yaml", std::ios::binary);
    ASSERT_TRUE(in);
    const std::string original((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto opened = YamlEditor::open("temple.scene.yaml", original);
    ASSERT_TRUE(opened) << opened.diagnostics().str();
    YamlEditor e = opened.take();
    const std::size_t lights = e.root().find("lights")->size();
    for (std::size_t i = 0; i < lights; ++i)
        ASSERT_FALSE(e.set("lights[" + std::to_string(i) + "].power", std::to_string(i + 1) + ".5").hasErrors());
    ASSERT_FALSE(e.set("camera.position", "[1, 2, 3]").hasErrors());
    EXPECT_EQ(changedLines(original, e.text()), static_cast<int>(lights) + 1);
    auto scene = parseScene(e.root());
    ASSERT_TRUE(scene) << scene.diagnostics().str();
    for (std::size_t i = 0; i < lights; ++i) EXPECT_FLOAT_EQ(scene->lights[i].power, static_cast<float>(i + 1) + 0.5f);
    EXPECT_EQ(scene->camera.position, glm::vec3(1, 2, 3));
}
