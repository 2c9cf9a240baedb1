// Saving editor changes into a scene file (editor/scene_save.hpp): what reloads is what was edited, every
// comment and untouched line stays, and an edit that would not read back writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "tessera/core/text.hpp"
#include "tessera/describe/document.hpp"
#include "tessera/editor/edit_history.hpp"
#include "tessera/editor/scene_save.hpp"

using namespace tessera;
using namespace tessera::editor;
using describe::SceneDesc;

namespace {

const std::string kTemple = "data/scenes/temple.scene.yaml";

std::string fileText(const std::string& path) {
    auto text = readTextFile(path);
    EXPECT_TRUE(text) << path;
    return text.value_or("");
}

SceneDesc parse(const std::string& text) {
    auto root = describe::parseDocument("scene.yaml", text);
    EXPECT_TRUE(root) << root.diagnostics().str();
    auto scene = describe::parseScene(*root);
    EXPECT_TRUE(scene) << scene.diagnostics().str();
    return scene ? scene.take() : SceneDesc{};
}

// The temple scene with comments: a line before each list and a trailing one on every item's first line.
std::string commentedTemple() {
    std::string out;
    int item = 0;
    const std::string text = fileText(kTemple);
    for (std::string_view line : splitLines(text)) {
        if (line == "lights:" || line == "objects:") out += "# the " + std::string(line.substr(0, line.size() - 1)) + "\n";
        out += std::string(line);
        if (line.starts_with("  - ")) out += "   # item " + std::to_string(item++);
        out += "\n";
    }
    return out;
}

std::vector<std::string> commentLines(const std::string& text) {
    std::vector<std::string> out;
    for (std::string_view line : splitLines(text))
        if (line.find('#') != std::string_view::npos) out.emplace_back(line.substr(line.find('#')));
    return out;
}

std::string commentsJoined(const std::string& text) {
    std::string out;
    for (const std::string& c : commentLines(text)) out += c + "\n";
    return out;
}

int linesNotIn(const std::string& a, const std::string& b) {
    std::multiset<std::string_view> lines;
    for (std::string_view l : splitLines(b)) lines.insert(l);
    int missing = 0;
    for (std::string_view l : splitLines(a)) {
        auto it = lines.find(l);
        if (it == lines.end()) ++missing;
        else lines.erase(it);
    }
    return missing;
}

}  // namespace

TEST(SceneSave, MovedObjectsAndRetunedLightsReloadAsEditedWithTheCommentsKept) {
    const std::string text = commentedTemple();
    ASSERT_GE(commentLines(text).size(), 20u);
    const SceneDesc saved = parse(text);
    ASSERT_GE(saved.objects.size(), 3u);
    ASSERT_GE(saved.lights.size(), 3u);
    SceneDesc edited = saved;
    edited.objects[2].transform.position += glm::vec3(0.25f, -1.0f / 3.0f, 2.0f);
    edited.objects[2].transform.rotationDegrees.y = 33.3f;
    edited.objects[1].transform.scale = glm::vec3(1.5f, 2.0f, 1.0f);
    edited.objects[0].name = "island: main";  // needs quoting
    edited.lights[1].power = 0.1f;
    edited.lights[2].shadow.pcfRadius = 3;
    edited.lights[2].shadow.depthBias = 0.0123f;
    edited.lights[0].direction = glm::vec3(-0.2f, -0.9f, 0.1f);
    edited.camera.position = glm::vec3(3.0f, 4.0f, 5.5f);
    edited.camera.fovDegrees = 42.0f;

    auto patched = patchScene(text, kTemple, saved, edited, SceneOrigins::identity(saved.objects.size(), saved.lights.size()));
    ASSERT_TRUE(patched) << patched.diagnostics().str();
    const SceneDesc reread = parse(*patched);
    EXPECT_EQ(reread.objects[2].transform.position, edited.objects[2].transform.position);
    EXPECT_EQ(reread.objects[2].transform.rotationDegrees, edited.objects[2].transform.rotationDegrees);
    EXPECT_EQ(reread.objects[1].transform.scale, edited.objects[1].transform.scale);
    EXPECT_EQ(reread.objects[0].name, "island: main");
    EXPECT_EQ(reread.lights[1].power, 0.1f);
    EXPECT_EQ(reread.lights[2].shadow.pcfRadius, 3);
    EXPECT_EQ(reread.lights[2].shadow.depthBias, 0.0123f);
    EXPECT_EQ(reread.lights[2].shadow.size, saved.lights[2].shadow.size);
    EXPECT_LT(glm::length(reread.lights[0].direction - glm::normalize(edited.lights[0].direction)), 1e-6f);
    EXPECT_EQ(reread.camera.position, edited.camera.position);
    EXPECT_EQ(reread.camera.target, saved.camera.target);
    EXPECT_EQ(reread.camera.fovDegrees, 42.0f);
    EXPECT_EQ(commentLines(*patched), commentLines(text));
    // Lines changed: the camera line, three object lines (some objects' transforms are one flow mapping
    // on one line), the name line, three light lines; at most one line per edited key.
    EXPECT_LE(linesNotIn(text, *patched), 10);
    EXPECT_GE(linesNotIn(text, *patched), 6);
}

// The light from everywhere: the environment's intensity, tint, rotation, the sky's turbidity and the fog, and the
// ambient, written into the temple's one-line flow mapping (keys inserted where missing), read back exactly.
TEST(SceneSave, EnvironmentAndAmbientReloadAsEdited) {
    const std::string text = commentedTemple();
    const SceneDesc saved = parse(text);
    ASSERT_TRUE(saved.environment.present);
    ASSERT_EQ(saved.environment.source, describe::EnvironmentSource::Sky);
    SceneDesc edited = saved;
    edited.environment.intensity = 0.45f;
    edited.environment.color = glm::vec3(1.0f, 0.9f, 0.8f);
    edited.environment.rotationDegrees = -30.0f;
    edited.environment.sky.turbidity = 3.5f;
    edited.environment.fog.density = 0.002f;
    edited.environment.fog.falloff = 40.0f;
    edited.environment.fog.color = glm::vec3(0.9f, 0.95f, 1.0f);
    edited.ambient = glm::vec3(0.02f, 0.03f, 0.05f);
    auto patched = patchScene(text, kTemple, saved, edited, SceneOrigins::identity(saved.objects.size(), saved.lights.size()));
    ASSERT_TRUE(patched) << patched.diagnostics().str();
    const SceneDesc reread = parse(*patched);
    EXPECT_EQ(reread.environment.intensity, 0.45f);
    EXPECT_EQ(reread.environment.color, edited.environment.color);
    EXPECT_EQ(reread.environment.rotationDegrees, -30.0f);
    EXPECT_EQ(reread.environment.sky.turbidity, 3.5f);
    EXPECT_EQ(reread.environment.sky.ground, saved.environment.sky.ground);
    EXPECT_EQ(reread.environment.fog.density, 0.002f);
    EXPECT_EQ(reread.environment.fog.falloff, 40.0f);
    EXPECT_EQ(reread.environment.fog.height, saved.environment.fog.height);
    EXPECT_EQ(reread.environment.fog.color, edited.environment.fog.color);
    EXPECT_EQ(reread.ambient, edited.ambient);
    EXPECT_EQ(commentLines(*patched), commentLines(text));
}

TEST(SceneSave, AddedAndRemovedObjectsAndLightsAreWrittenInTheFilesStyle) {
    const std::string text = commentedTemple();
    const SceneDesc saved = parse(text);
    SceneDesc edited = saved;
    SceneOrigins origins = SceneOrigins::identity(saved.objects.size(), saved.lights.size());
    // Remove the second object and the last light; add a box and a spot light.
    edited.objects.erase(edited.objects.begin() + 1);
    origins.objects.erase(origins.objects.begin() + 1);
    edited.lights.pop_back();
    origins.lights.pop_back();
    describe::Object box;
    box.name = "crate";
    box.mesh.kind = describe::MeshKind::Box;
    box.mesh.boxSize = {1.0f, 0.5f, 2.0f};
    box.material = "data/materials/wood.material.yaml";
    box.transform.position = {1.0f, 6.0f, 0.5f};
    box.castShadows = false;
    edited.objects.push_back(box);
    origins.objects.push_back(kNew);
    describe::Light spot;
    spot.name = "new spot";
    spot.type = describe::LightType::Spot;
    spot.position = {0, 10, 0};
    spot.shadow.enabled = true;
    spot.shadow.size = 256;
    edited.lights.push_back(spot);
    origins.lights.push_back(kNew);

    auto patched = patchScene(text, kTemple, saved, edited, origins);
    ASSERT_TRUE(patched) << patched.diagnostics().str();
    const SceneDesc reread = parse(*patched);
    ASSERT_EQ(reread.objects.size(), saved.objects.size());
    EXPECT_EQ(reread.objects[1].name, saved.objects[2].name);
    EXPECT_EQ(reread.objects.back().name, "crate");
    EXPECT_EQ(reread.objects.back().mesh.kind, describe::MeshKind::Box);
    EXPECT_EQ(reread.objects.back().mesh.boxSize, box.mesh.boxSize);
    EXPECT_FALSE(reread.objects.back().castShadows);
    ASSERT_EQ(reread.lights.size(), saved.lights.size());
    EXPECT_EQ(reread.lights.back().name, "new spot");
    EXPECT_TRUE(reread.lights.back().shadow.enabled);
    EXPECT_EQ(reread.lights.back().shadow.size, 256);
    // The new object is written as block lines like the others, not one long flow line.
    EXPECT_NE(patched->find("\n  - name: crate\n    mesh: {type: box, size: [1, 0.5, 2]}\n"), std::string::npos) << *patched;
    // Comments stay unless they were on the removed items' own lines.
    EXPECT_EQ(linesNotIn(commentsJoined(*patched), commentsJoined(text)), 0);
}

TEST(SceneSave, AModelSpeltAsAMeshKeepsItsSpellingAndItsMaterial) {
    // The temple's pastry is `mesh: {type: model, file: ...}, material: ...`, read as a model placement: a changed
    // material is saved in place, and a new object of that kind is written in the same spelling.
    const std::string text = fileText(kTemple);
    const SceneDesc saved = parse(text);
    std::size_t pastry = saved.objects.size();
    for (std::size_t i = 0; i < saved.objects.size(); ++i)
        if (saved.objects[i].name == "pastry") pastry = i;
    ASSERT_LT(pastry, saved.objects.size());
    ASSERT_TRUE(saved.objects[pastry].model && saved.objects[pastry].hasMaterial());
    SceneDesc edited = saved;
    SceneOrigins origins = SceneOrigins::identity(saved.objects.size(), saved.lights.size());
    edited.objects[pastry].material = "data/materials/wood.material.yaml";
    describe::Object copy = saved.objects[pastry];
    copy.name = "second pastry";
    edited.objects.push_back(copy);
    origins.objects.push_back(kNew);
    auto patched = patchScene(text, kTemple, saved, edited, origins);
    ASSERT_TRUE(patched) << patched.diagnostics().str();
    const SceneDesc reread = parse(*patched);
    ASSERT_EQ(reread.objects.size(), saved.objects.size() + 1);
    EXPECT_EQ(reread.objects[pastry].material, "data/materials/wood.material.yaml");
    ASSERT_TRUE(reread.objects[pastry].model);
    EXPECT_EQ(reread.objects[pastry].model->file, saved.objects[pastry].model->file);
    const describe::Object& added = reread.objects.back();
    EXPECT_EQ(added.name, "second pastry");
    EXPECT_EQ(added.mesh.kind, describe::MeshKind::Model);
    EXPECT_EQ(added.material, saved.objects[pastry].material);
    ASSERT_TRUE(added.model);
    EXPECT_EQ(added.model->file, saved.objects[pastry].model->file);
    ASSERT_EQ(added.model->animations.size(), 1u);
    EXPECT_EQ(added.model->animations[0].name, "none");
}

TEST(SceneSave, UndoingEveryEditSavesTheFileByteForByte) {
    const std::string text = fileText(kTemple);
    const SceneDesc saved = parse(text);
    SceneDesc scene = saved;
    EditHistory history;
    for (int frame = 0; frame < 20; ++frame) {  // a drag
        const glm::vec3 before = scene.objects[3].transform.position;
        scene.objects[3].transform.position.x += 0.1f;
        history.change<glm::vec3>("move", "objects[3].position", before, scene.objects[3].transform.position,
                                  [&scene](const glm::vec3& v) { scene.objects[3].transform.position = v; });
    }
    history.closeMerge();
    const float power = scene.lights[0].power;
    scene.lights[0].power = 9.0f;
    history.change<float>("power", "lights[0].power", power, 9.0f, [&scene](const float& v) { scene.lights[0].power = v; });
    EXPECT_EQ(history.size(), 2u);
    const auto origins = SceneOrigins::identity(saved.objects.size(), saved.lights.size());
    auto edited = patchScene(text, kTemple, saved, scene, origins);
    ASSERT_TRUE(edited) << edited.diagnostics().str();
    EXPECT_NE(*edited, text);
    while (history.undo()) {}
    auto unchanged = patchScene(text, kTemple, saved, scene, origins);
    ASSERT_TRUE(unchanged) << unchanged.diagnostics().str();
    EXPECT_EQ(*unchanged, text);
    while (history.redo()) {}
    auto again = patchScene(text, kTemple, saved, scene, origins);
    ASSERT_TRUE(again);
    EXPECT_EQ(*again, *edited);
}

TEST(SceneSave, AnEditThatWouldNotReadBackWritesNothing) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tessera_scene_save_test";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "s.scene.yaml").string();
    // An old `bias` the reader converts: the editor's switch to metres cannot be written in place (the old key
    // would still win), so saving must refuse rather than write a file that loads differently.
    const std::string text =
        "schema: scene/1\n# keep me\npipeline: data/pipelines/forward.pipeline.yaml\ncamera: {position: [0, 2, 8], target: [0, 0, 0]}\nlights:\n"
        "  - {name: sun, type: directional, direction: [0, -1, 0], shadow: {bias: 0.002}}\nobjects: []\n";
    ASSERT_TRUE(writeFileAtomically(path, text));
    const SceneDesc saved = parse(text);
    ASSERT_EQ(saved.lights.size(), 1u);
    ASSERT_GE(saved.lights[0].shadow.legacyBias, 0.0f);
    SceneDesc edited = saved;
    edited.lights[0].shadow.legacyBias = -1.0f;
    edited.lights[0].shadow.depthBias = 0.01f;
    const Diagnostics d = saveScene(path, saved, edited, SceneOrigins::identity(0, 1));
    EXPECT_TRUE(d.hasErrors());
    EXPECT_TRUE(d.contains("nothing is written")) << d.str();
    EXPECT_EQ(fileText(path), text);
    // A plain edit of the same flow-style file is written, and reads back.
    edited = saved;
    edited.lights[0].power = 3.0f;
    const Diagnostics ok = saveScene(path, saved, edited, SceneOrigins::identity(0, 1));
    EXPECT_FALSE(ok.hasErrors()) << ok.str();
    EXPECT_EQ(parse(fileText(path)).lights[0].power, 3.0f);
    EXPECT_NE(fileText(path).find("# keep me"), std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST(SceneSave, NamesAreQuotedOnlyWhenTheyWouldReadAsSomethingElse) {
    EXPECT_EQ(yamlString("red spot"), "red spot");
    EXPECT_EQ(yamlString("data/materials/brick.material.yaml"), "data/materials/brick.material.yaml");
    EXPECT_EQ(yamlString("yes"), "\"yes\"");
    EXPECT_EQ(yamlString("12"), "\"12\"");
    EXPECT_EQ(yamlString("a: b"), "\"a: b\"");
    EXPECT_EQ(yamlString("say \"hi\" #1"), "\"say \\\"hi\\\" #1\"");
    EXPECT_EQ(yamlString(""), "\"\"");
}

// Issue #38 defect 7: a move along x rewrote the components the user did not change (`[0.0, 2.0, 0.0]` became
// `[1.9633286, 2, 0]`). The untouched components keep their own text, in flow and block layouts alike.
TEST(SceneSave, UntouchedComponentsOfAnEditedVectorKeepTheirText) {
    const std::string text = "schema: scene/1\npipeline: data/pipelines/forward.pipeline.yaml\n"
                             "camera: {position: [0.0, 5.00, 11], target: [0, 1.0, 0]}\n"
                             "lights:\n  - name: lamp\n    type: point\n    position: [1.50, 2.0, -0.0]\n    color: [1.0, 0.9, 0.8]\n"
                             "objects:\n  - name: box\n    mesh: {type: box}\n    material: data/materials/brick.material.yaml\n"
                             "    transform: {position: [0.0, 2.0, 0.0], rotation: [0.0, 45.0, 0.0]}\n";
    const SceneDesc saved = parse(text);
    SceneDesc edited = saved;
    edited.objects[0].transform.position.x = 1.9633286f;
    edited.objects[0].transform.rotationDegrees.z = 10.0f;
    edited.lights[0].position.y = 2.5f;
    edited.camera.position.z = 12.0f;
    auto patched = patchScene(text, "s.scene.yaml", saved, edited, SceneOrigins::identity(1, 1));
    ASSERT_TRUE(patched) << patched.diagnostics().str();
    EXPECT_NE(patched->find("transform: {position: [1.9633286, 2.0, 0.0], rotation: [0.0, 45.0, 10]}"), std::string::npos) << *patched;
    EXPECT_NE(patched->find("    position: [1.50, 2.5, -0.0]\n"), std::string::npos) << *patched;
    EXPECT_NE(patched->find("camera: {position: [0.0, 5.00, 12], target: [0, 1.0, 0]}"), std::string::npos) << *patched;
    EXPECT_NE(patched->find("    color: [1.0, 0.9, 0.8]\n"), std::string::npos) << "an unedited vector is not touched at all";
    const SceneDesc reread = parse(*patched);
    EXPECT_EQ(reread.objects[0].transform.position, edited.objects[0].transform.position);
    EXPECT_EQ(reread.lights[0].position, edited.lights[0].position);
}
