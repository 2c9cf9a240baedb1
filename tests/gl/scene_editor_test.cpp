// The scene editor on a real renderer (ui/scene_editor.hpp): moving an object and retuning a light show in
// the frame, undo and redo give back the very same frames, saving writes the file that reloads to the same
// frame, and the history survives that reload.
#if TESSERA_HAVE_UI
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "gl_fixture.hpp"
#include "imgui_frames.hpp"
#include "tessera/core/text.hpp"
#include "tessera/describe/yaml_patch.hpp"
#include "tessera/render/hot_reload.hpp"
#include "tessera/ui/gizmo.hpp"
#include "tessera/ui/material_edits.hpp"
#include "tessera/ui/scene_editor.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;

int differingPixels(const asset::ImageData& a, const asset::ImageData& b) {
    if (a.bytes.size() != b.bytes.size()) return -1;
    int n = 0;
    for (std::size_t i = 0; i < a.bytes.size(); i += 4)
        if (a.bytes[i] != b.bytes[i] || a.bytes[i + 1] != b.bytes[i + 1] || a.bytes[i + 2] != b.bytes[i + 2]) ++n;
    return n;
}

class SceneEditorGl : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        mDir = fs::temp_directory_path() / "tessera_scene_editor";
        fs::remove_all(mDir);
        fs::create_directories(mDir);
        // The anti-aliasing test's scene, with comments, in a scratch folder (saving must not touch the project).
        std::string text = readTextFile("tests/data/scenes/aa_edges.scene.yaml").value_or("");
        ASSERT_FALSE(text.empty());
        text = "# An editor test scene: this comment must survive saving.\n" + text;
        text.replace(text.find("  - name: ball"), 14, "  - name: ball   # the one that moves");
        mScene = (mDir / "edit.scene.yaml").string();
        ASSERT_TRUE(writeFileAtomically(mScene, text));
        asset::AssetRoots roots = GlTest::roots();
        roots.allowFolderOf(mScene);
        mReloader = std::make_unique<render::HotReloader>(render::HotReloadOptions{roots, effect::capabilitiesOf(headless().device), mScene}, logger());
        ASSERT_TRUE(mReloader->load());
        mEditor.setAutosaveFolder(mDir / "autosave");
        attach();
    }
    void TearDown() override {
        mReloader.reset();
        fs::remove_all(mDir);
        GlTest::TearDown();
    }
    void attach() { mEditor.attach(mReloader->renderer(), mReloader->generation(), mReloader->roots()); }
    asset::ImageData frame() {
        render::Renderer* r = mReloader->renderer();
        if (!r) return {};
        r->render({160, 90});
        return r->readOutput();
    }
    // Everything from the files again, as F5 does.
    void reloadAll() {
        asset::FileChanges all;
        all.overflow = true;
        (void)mReloader->apply(all);
        attach();
    }
    std::size_t objectIndex(const std::string& name) {
        const auto& objects = mReloader->renderer()->scene().desc().objects;
        for (std::size_t i = 0; i < objects.size(); ++i)
            if (objects[i].name == name) return i;
        ADD_FAILURE() << "no object " << name;
        return 0;
    }

    fs::path mDir;
    std::string mScene;
    std::unique_ptr<render::HotReloader> mReloader;
    ui::SceneEditor mEditor;
};

TEST_F(SceneEditorGl, UndoRedoAndSaveGiveBackTheSameFramesThroughAReload) {
    const asset::ImageData original = frame();
    const std::size_t ball = objectIndex("ball");
    describe::Transform moved = mReloader->renderer()->scene().desc().objects[ball].transform;
    // A drag over several frames: one undo step.
    for (int step = 1; step <= 4; ++step) {
        moved.position.x -= 0.25f;
        mEditor.setTransform(ball, moved);
        (void)frame();
    }
    EXPECT_EQ(mEditor.history().size(), 1u);
    const asset::ImageData afterMove = frame();
    EXPECT_GT(differingPixels(original, afterMove), 200) << "the ball did not move in the frame";
    describe::Light sun = mReloader->renderer()->scene().desc().lights[0];
    sun.power *= 0.5f;
    mEditor.setLight(0, sun, false);
    const asset::ImageData afterLight = frame();
    EXPECT_GT(differingPixels(afterMove, afterLight), 1000) << "the sun's power did not change the frame";
    EXPECT_TRUE(mEditor.dirty());

    ASSERT_TRUE(mEditor.undo());
    EXPECT_EQ(differingPixels(frame(), afterMove), 0);
    ASSERT_TRUE(mEditor.undo());
    EXPECT_EQ(differingPixels(frame(), original), 0) << "undo must give back the very same frame";
    EXPECT_FALSE(mEditor.dirty());
    ASSERT_TRUE(mEditor.redo());
    ASSERT_TRUE(mEditor.redo());
    EXPECT_EQ(differingPixels(frame(), afterLight), 0);

    // Unsaved edits go to the side file (as saving would write the scene), and leave it when saved.
    mEditor.autosave(100.0);
    const fs::path side = mEditor.autosaveStore().sideFile(mScene);
    ASSERT_TRUE(fs::exists(side));
    const std::string autosaved = readTextFile(side.string()).value_or("");
    EXPECT_NE(autosaved.find("power: " + describe::formatYamlNumber(sun.power)), std::string::npos) << autosaved;
    EXPECT_NE(autosaved.find("# the one that moves"), std::string::npos);

    // Saved, then reloaded from the file (a new renderer): the same frame, the comments kept.
    const Diagnostics saved = mEditor.save();
    ASSERT_FALSE(saved.hasErrors()) << saved.str();
    EXPECT_FALSE(mEditor.dirty());
    const std::string text = readTextFile(mScene).value_or("");
    EXPECT_NE(text.find("# An editor test scene: this comment must survive saving."), std::string::npos);
    EXPECT_NE(text.find("  - name: ball   # the one that moves"), std::string::npos) << text;
    mEditor.autosave(200.0);
    EXPECT_FALSE(fs::exists(side)) << "saved: the side file goes";
    const std::uint64_t generation = mReloader->generation();
    reloadAll();
    ASSERT_GT(mReloader->generation(), generation) << "the scene was not rebuilt from its file";
    EXPECT_EQ(differingPixels(frame(), afterLight), 0) << "the saved file does not reload to the edited frame";

    // The history outlives the reload: undo still works on the new renderer, and unsaved edits survive another.
    ASSERT_TRUE(mEditor.undo());
    EXPECT_EQ(differingPixels(frame(), afterMove), 0);
    EXPECT_TRUE(mEditor.dirty());
    reloadAll();
    EXPECT_TRUE(mEditor.dirty());
    EXPECT_EQ(differingPixels(frame(), afterMove), 0) << "unsaved edits were lost in a reload";
}

// The gizmo through the editor: a scale drag and a rotate drag of the ball over many frames are one undo step
// each; undo gives back the very same transform and frame, and the saved file the turned one.
TEST_F(SceneEditorGl, GizmoDragsAreOneUndoStepEachAndSaveTheirAngles) {
    const std::size_t ball = objectIndex("ball");
    const asset::ImageData original = frame();
    const describe::Transform before = mReloader->renderer()->scene().desc().objects[ball].transform;
    const describe::Camera& c = mReloader->renderer()->scene().desc().camera;
    const glm::mat4 vp = glm::perspective(glm::radians(c.fovDegrees), 16.0f / 9.0f, 0.1f, 100.0f) * glm::lookAt(c.position, c.target, glm::vec3(0, 1, 0));
    const ui::GizmoView view{vp, {1280.0f, 720.0f}};
    mEditor.selectObject(ball);
    ImGuiFrames frames;
    auto dragPath = [&](const std::vector<glm::vec2>& path) {
        auto step = [&](const glm::vec2& at, bool down) { frames.frame(at, down, [&] { mEditor.manipulate(vp, 1280, 720); }); };
        step(path.front(), false);
        for (const glm::vec2& p : path) step(p, true);
        step(path.back(), false);
    };
    const float length = ui::Gizmo::handleLength(view, before.position);
    auto at = [&](const glm::vec3& p) { return ui::toScreen(view, p).value_or(glm::vec2(0.0f)); };
    // Scale along the ball's x: grabbed at 0.9 of the handle, let go at 1.8 of it (2x), in 10 frames.
    mEditor.setGizmo(ui::GizmoMode::Scale, ui::GizmoSpace::Local);
    std::vector<glm::vec2> path;
    for (int i = 0; i <= 10; ++i) path.push_back(at(before.position + glm::vec3(length * (0.9f + 0.09f * static_cast<float>(i)), 0, 0)));
    dragPath(path);
    const describe::Transform scaled = mReloader->renderer()->scene().desc().objects[ball].transform;
    // The ratio of the axis points under the cursor's whole pixels at the end and at the grab (about 2).
    const glm::vec3 x(1, 0, 0);
    const float ratio = *ui::axisParameterUnder(view, before.position, x, mousePixel(path.back())) / *ui::axisParameterUnder(view, before.position, x, mousePixel(path.front()));
    EXPECT_NEAR(ratio, 2.0f, 0.03f);
    EXPECT_NEAR(scaled.scale.x, before.scale.x * ratio, 1e-5f);
    EXPECT_EQ(scaled.scale.y, before.scale.y);
    EXPECT_EQ(mEditor.history().size(), 1u) << "a drag over ten frames is one step";
    const asset::ImageData wide = frame();
    EXPECT_GT(differingPixels(original, wide), 100) << "the ball did not widen in the frame";
    // Rotate about world y by a quarter turn, in 6 frames.
    mEditor.setGizmo(ui::GizmoMode::Rotate, ui::GizmoSpace::World);
    const auto [u, v] = ui::ringBasis({0, 1, 0});
    const float radius = length * ui::Gizmo::kRingRadius;
    path.clear();
    for (int i = 0; i <= 6; ++i) {
        const float a = 0.2f + 1.5707963f * static_cast<float>(i) / 6.0f;
        path.push_back(at(before.position + (u * std::cos(a) + v * std::sin(a)) * radius));
    }
    dragPath(path);
    const describe::Transform turned = mReloader->renderer()->scene().desc().objects[ball].transform;
    EXPECT_EQ(mEditor.history().size(), 2u);
    const float swept = sweptAngle(view, before.position, {0, 1, 0}, path);
    EXPECT_NEAR(swept, 1.5707963f, 0.05f);
    const glm::mat3 expected = glm::mat3(glm::rotate(glm::mat4(1.0f), swept, glm::vec3(0, 1, 0))) * ui::rotationOf(before.rotationDegrees);
    const glm::mat3 got = ui::rotationOf(turned.rotationDegrees);
    for (int col = 0; col < 3; ++col) EXPECT_LT(glm::length(got[col] - expected[col]), 1e-4f) << "column " << col;
    const asset::ImageData afterTurn = frame();
    EXPECT_GT(differingPixels(wide, afterTurn), 100) << "the widened ball did not turn in the frame";

    ASSERT_TRUE(mEditor.undo());
    EXPECT_EQ(mReloader->renderer()->scene().desc().objects[ball].transform.rotationDegrees, scaled.rotationDegrees);
    ASSERT_TRUE(mEditor.undo());
    const describe::Transform undone = mReloader->renderer()->scene().desc().objects[ball].transform;
    EXPECT_EQ(undone.position, before.position);
    EXPECT_EQ(undone.rotationDegrees, before.rotationDegrees);
    EXPECT_EQ(undone.scale, before.scale);
    EXPECT_EQ(differingPixels(frame(), original), 0) << "undo must give back the very same frame";
    ASSERT_TRUE(mEditor.redo());
    ASSERT_TRUE(mEditor.redo());
    const Diagnostics saved = mEditor.save();
    ASSERT_FALSE(saved.hasErrors()) << saved.str();
    reloadAll();
    EXPECT_EQ(differingPixels(frame(), afterTurn), 0) << "the saved angles do not reload to the turned ball";
}

// The light from everywhere through the editor: the ambient raised shows in the frame, undo gives the very
// frame back, and the saved file reloads to the edited frame.
TEST_F(SceneEditorGl, AmbientEditsUndoAndSaveExactly) {
    const asset::ImageData original = frame();
    describe::Environment environment = mReloader->renderer()->scene().desc().environment;
    mEditor.setEnvironment(environment, glm::vec3(0.3f, 0.25f, 0.2f));
    const asset::ImageData brighter = frame();
    EXPECT_GT(differingPixels(original, brighter), 1000);
    EXPECT_TRUE(mEditor.dirty());
    ASSERT_TRUE(mEditor.undo());
    EXPECT_EQ(differingPixels(frame(), original), 0);
    ASSERT_TRUE(mEditor.redo());
    const Diagnostics saved = mEditor.save();
    ASSERT_FALSE(saved.hasErrors()) << saved.str();
    EXPECT_NE(readTextFile(mScene).value_or("").find("ambient: [0.3, 0.25, 0.2]"), std::string::npos);
    reloadAll();
    EXPECT_EQ(differingPixels(frame(), brighter), 0);
}

// A rename and a material change through the editor: the scene's description says them (edit API: setObjectName and
// an object built again), each undoes, and the save writes both in place.
TEST_F(SceneEditorGl, RenameAndMaterialChangeUndoAndSave) {
    const asset::ImageData original = frame();
    const auto& objects = mReloader->renderer()->scene().desc().objects;
    std::size_t target = objects.size();
    for (std::size_t i = 0; i < objects.size() && target == objects.size(); ++i)
        if (objects[i].hasMaterial() && objects[i].mesh.kind != describe::MeshKind::PatchGrid) target = i;
    ASSERT_LT(target, objects.size());
    const std::string name = objects[target].name, material = objects[target].material;
    mEditor.setName(target, "renamed thing");
    EXPECT_EQ(mReloader->renderer()->scene().desc().objects[target].name, "renamed thing");
    EXPECT_EQ(differingPixels(frame(), original), 0) << "a name draws nothing";
    const std::string other = material == "data/materials/wood.material.yaml" ? "data/materials/stone.material.yaml" : "data/materials/wood.material.yaml";
    ASSERT_FALSE(mEditor.setMaterial(target, other).hasErrors());
    EXPECT_EQ(mReloader->renderer()->scene().desc().objects[target].material, other);
    const asset::ImageData changed = frame();
    EXPECT_GT(differingPixels(changed, original), 0) << "the object drawn with " << other;
    ASSERT_TRUE(mEditor.undo());
    EXPECT_EQ(mReloader->renderer()->scene().desc().objects[target].material, material);
    EXPECT_EQ(differingPixels(frame(), original), 0);
    ASSERT_TRUE(mEditor.undo());
    EXPECT_EQ(mReloader->renderer()->scene().desc().objects[target].name, name);
    ASSERT_TRUE(mEditor.redo());
    ASSERT_TRUE(mEditor.redo());
    const Diagnostics saved = mEditor.save();
    ASSERT_FALSE(saved.hasErrors()) << saved.str();
    const std::string text = readTextFile(mScene).value_or("");
    EXPECT_NE(text.find("renamed thing"), std::string::npos) << text;
    EXPECT_NE(text.find(other), std::string::npos) << text;
    reloadAll();
    EXPECT_EQ(differingPixels(frame(), changed), 0) << "the saved file reloads to the edited frame";
}

// KHR_materials_variants in the editor: a model's variant chosen (the object built again with it), undone and redone to
// the same frames, an unknown one refused with nothing recorded, and saved both as a new object's `model:` block and in
// place in the file, which reloads to the edited frame.
TEST_F(SceneEditorGl, AModelsVariantIsChosenUndoneAndSaved) {
    ASSERT_FALSE(mEditor.addModel("data/models/variants.gltf", {0.0f, 1.0f, 0.5f}).hasErrors());
    const std::size_t box = mReloader->renderer()->scene().desc().objects.size() - 1;
    ASSERT_TRUE(mReloader->renderer()->scene().desc().objects[box].model);
    const asset::ImageData red = frame();
    ASSERT_FALSE(mEditor.setModelVariant(box, "green").hasErrors());
    EXPECT_EQ(mReloader->renderer()->scene().desc().objects[box].model->variant, "green");
    const asset::ImageData green = frame();
    EXPECT_GT(differingPixels(red, green), 50) << "the green variant draws the box green";
    const std::size_t steps = mEditor.history().size();
    EXPECT_TRUE(mEditor.setModelVariant(box, "bleu").hasErrors());
    EXPECT_EQ(mEditor.history().size(), steps);
    EXPECT_EQ(differingPixels(frame(), green), 0) << "a variant the file lacks changes nothing";
    ASSERT_TRUE(mEditor.undo());
    EXPECT_EQ(differingPixels(frame(), red), 0);
    ASSERT_TRUE(mEditor.redo());
    EXPECT_EQ(differingPixels(frame(), green), 0);

    Diagnostics saved = mEditor.save();
    ASSERT_FALSE(saved.hasErrors()) << saved.str();
    std::string text = readTextFile(mScene).value_or("");
    EXPECT_NE(text.find("variant: green"), std::string::npos) << text;
    reloadAll();
    EXPECT_EQ(differingPixels(frame(), green), 0) << "the saved file reloads to the edited frame";
    // Now an object of the file: patched in place.
    const std::size_t inFile = objectIndex(mReloader->renderer()->scene().desc().objects[box].name);
    ASSERT_FALSE(mEditor.setModelVariant(inFile, "blue").hasErrors());
    const asset::ImageData blue = frame();
    EXPECT_GT(differingPixels(green, blue), 50);
    saved = mEditor.save();
    ASSERT_FALSE(saved.hasErrors()) << saved.str();
    text = readTextFile(mScene).value_or("");
    EXPECT_NE(text.find("variant: blue"), std::string::npos) << text;
    EXPECT_NE(text.find("this comment must survive saving"), std::string::npos);
    reloadAll();
    EXPECT_EQ(differingPixels(frame(), blue), 0);
}

// Issue #38 item 3: a glTF opened on its own, a material edited, "Save as scene": the new scene places the model with the
// edit as a `materials:` override, reloads to the edited frame (not the file's), and a second material named alike in
// the file is retuned by its index alone.
TEST_F(SceneEditorGl, AModelViewedOnItsOwnIsSavedAsASceneWithItsEditsAsOverrides) {
    // The variants box, with a second, unused material named as the first (a file that names two alike).
    nlohmann::json doc = nlohmann::json::parse(std::ifstream("data/models/variants.gltf"));
    doc["materials"][1]["name"] = "red";
    doc.erase("extensionsUsed");
    doc["extensions"].erase("KHR_materials_variants");
    for (auto& mesh : doc["meshes"])
        for (auto& primitive : mesh["primitives"]) primitive.erase("extensions");
    doc["extensionsUsed"] = {"KHR_materials_unlit"};
    const std::string model = (mDir / "box.gltf").string();
    std::ofstream(model) << doc.dump(1);
    asset::AssetRoots roots = GlTest::roots();
    roots.allowFolderOf(model);
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), model, logger());
    ASSERT_TRUE(renderer) << renderer.diagnostics().str();
    render::Renderer& r = **renderer;
    r.frame().setSwitch("dof", false);
    auto draw = [](render::Renderer& with) {
        with.render({96, 54});
        return with.frame().readOutput();
    };
    const asset::ImageData before = draw(r);
    ui::SceneEditor editor;
    editor.attach(&r, 1, roots);
    // The material panel's edit: the box's material (glTF index 0, the object named after the file) turned yellow.
    const std::string key = model + "#gltf:box:0";
    ASSERT_TRUE(lib->materials().count(key)) << key;
    effect::Material& material = *lib->materials().at(key);
    ASSERT_TRUE(material.set("baseColorFactor", {1.0f, 0.8f, 0.0f, 1.0f}));
    ui::MaterialEdits edits;
    edits.record(key, material, {"baseColorFactor"});
    const asset::ImageData edited = draw(r);
    EXPECT_GT(differingPixels(before, edited), 200);
    const std::vector<editor::ModelOverride> overrides = edits.modelOverrides(*r.scene().models().at(0).data, "box", *lib);
    ASSERT_EQ(overrides.size(), 1u);
    EXPECT_EQ(overrides[0].material, "#0") << "two materials are named 'red': the override names the index";
    const std::string scene = (mDir / "box.scene.yaml").string();
    const Diagnostics saved = editor.saveModelViewAs(scene, r.scene().desc().camera, overrides);
    ASSERT_FALSE(saved.hasErrors()) << saved.str();
    EXPECT_TRUE(editor.saveModelViewAs(scene, r.scene().desc().camera, overrides).hasErrors()) << "never over an existing file";
    const std::string text = readTextFile(scene).value_or("");
    EXPECT_NE(text.find("\"#0\": {baseColorFactor: [1, 0.8, 0, 1]}"), std::string::npos) << text;
    // The saved scene, loaded as a scene: the edited frame, from a library that never saw the edit.
    auto otherLib = freshLibrary();
    auto reloaded = render::Renderer::create(*otherLib, state(), scene, logger());
    ASSERT_TRUE(reloaded) << reloaded.diagnostics().str() << text;
    (*reloaded)->frame().setSwitch("dof", false);
    const asset::ImageData again = draw(**reloaded);
    EXPECT_LE(differingPixels(again, edited), 5) << text;
    EXPECT_GT(differingPixels(again, before), 200);
}

// An artist's small scene without a text editor: primitives and a model added, an object deleted, a light
// added; every step undoes to the frame before it, and the saved file reloads to the edited frame.
TEST_F(SceneEditorGl, ObjectsAndLightsAddedAndDeletedUndoAndSaveExactly) {
    const asset::ImageData original = frame();
    const std::size_t objects = mReloader->renderer()->scene().desc().objects.size();
    ASSERT_FALSE(mEditor.addObject(mEditor.newObject(describe::MeshKind::Box, {0.0f, 1.7f, 0.8f}, "data/materials/wood.material.yaml")).hasErrors());
    const asset::ImageData withBox = frame();
    EXPECT_GT(differingPixels(original, withBox), 100);
    ASSERT_FALSE(mEditor.addObject(mEditor.newObject(describe::MeshKind::Model, {-0.4f, 0.2f, 1.0f}, "data/materials/pastry.material.yaml",
                                                     "data/models/pastry.obj"))
                     .hasErrors());
    const asset::ImageData withModel = frame();
    EXPECT_GT(differingPixels(withBox, withModel), 30);
    EXPECT_EQ(mReloader->renderer()->scene().desc().objects.size(), objects + 2);
    mEditor.removeObject(objectIndex("rod"));
    const asset::ImageData withoutRod = frame();
    EXPECT_GT(differingPixels(withModel, withoutRod), 20);
    mEditor.addLight(mEditor.newLight(describe::LightType::Point, {0.5f, 2.0f, 2.0f}));
    const asset::ImageData lit = frame();
    EXPECT_GT(differingPixels(withoutRod, lit), 500);
    // A material that does not load: nothing changes, and nothing is recorded.
    const std::size_t steps = mEditor.history().size();
    EXPECT_TRUE(mEditor.addObject(mEditor.newObject(describe::MeshKind::Sphere, {}, "data/materials/missing.material.yaml")).hasErrors());
    EXPECT_EQ(mEditor.history().size(), steps);
    EXPECT_EQ(differingPixels(frame(), lit), 0);

    for (const asset::ImageData* expected : {&withoutRod, &withModel, &withBox, &original}) {
        ASSERT_TRUE(mEditor.undo());
        EXPECT_EQ(differingPixels(frame(), *expected), 0) << "after undoing " << mEditor.history().redoLabel();
    }
    while (mEditor.redo()) {}
    EXPECT_EQ(differingPixels(frame(), lit), 0);

    const Diagnostics saved = mEditor.save();
    ASSERT_FALSE(saved.hasErrors()) << saved.str();
    const std::string text = readTextFile(mScene).value_or("");
    EXPECT_EQ(text.find("name: rod"), std::string::npos) << text;
    EXPECT_NE(text.find("  - name: box 2\n    mesh: {type: box, size: [1, 1, 1]}"), std::string::npos) << text;
    EXPECT_NE(text.find("name: pastry"), std::string::npos);
    EXPECT_NE(text.find("name: point light"), std::string::npos);
    reloadAll();
    EXPECT_EQ(differingPixels(frame(), lit), 0) << "the saved file does not reload to the edited frame";
    EXPECT_FALSE(mEditor.dirty());
    // Undo across the reload still takes the light out again.
    ASSERT_TRUE(mEditor.undo());
    EXPECT_EQ(differingPixels(frame(), withoutRod), 0);
    // Unsaved structure survives a reload too.
    reloadAll();
    EXPECT_EQ(differingPixels(frame(), withoutRod), 0);
}

// Issue #38 defect 3: "Quit without saving" kept the autosave, so the next start offered to restore the edit the user
// had declined. Discarding removes the side file, and later frames (before the window closes) write none.
TEST_F(SceneEditorGl, QuitWithoutSavingDiscardsTheAutosave) {
    describe::Transform moved = mReloader->renderer()->scene().desc().objects[objectIndex("rod")].transform;
    moved.position.x += 0.5f;
    mEditor.setTransform(objectIndex("rod"), moved);
    mEditor.autosave(100.0);
    const fs::path side = mEditor.autosaveStore().sideFile(mScene);
    ASSERT_TRUE(fs::exists(side)) << "the edit was autosaved";
    mEditor.discardEdits();
    EXPECT_FALSE(fs::exists(side));
    moved.position.x += 0.5f;
    mEditor.setTransform(objectIndex("rod"), moved);
    mEditor.autosave(200.0);
    EXPECT_FALSE(fs::exists(side)) << "not written again while quitting";
    EXPECT_FALSE(mEditor.autosaveStore().pending(mScene)) << "nothing to restore on the next start";
}

// Issue #38 defect 11: Delete, Ctrl+D and F2 did nothing on the selection. The shortcuts' commands on a selected
// object: duplicate (a new object, selected, drawn), rename (the inspector's name field asked for the keyboard
// once), delete (gone, one undo step); with nothing selected they do nothing.
TEST_F(SceneEditorGl, TheSelectionsShortcutsDuplicateRenameAndDelete) {
    using Command = editor::SceneEditing::Command;
    const asset::ImageData original = frame();
    const std::size_t objects = mReloader->renderer()->scene().desc().objects.size();
    mEditor.clearSelection();
    EXPECT_FALSE(mEditor.run(Command::Delete));
    EXPECT_FALSE(mEditor.run(Command::Duplicate));
    EXPECT_FALSE(mEditor.run(Command::Rename));
    EXPECT_EQ(mReloader->renderer()->scene().desc().objects.size(), objects);
    const std::size_t rod = objectIndex("rod");
    mEditor.selectObject(rod);
    ASSERT_TRUE(mEditor.run(Command::Duplicate));
    ASSERT_EQ(mReloader->renderer()->scene().desc().objects.size(), objects + 1);
    EXPECT_EQ(mEditor.selectedObject(), static_cast<int>(objects)) << "the copy is selected";
    ASSERT_TRUE(mEditor.run(Command::Rename));
    EXPECT_TRUE(mEditor.takeRenameRequest());
    EXPECT_FALSE(mEditor.takeRenameRequest()) << "once";
    ASSERT_TRUE(mEditor.run(Command::Delete));
    mEditor.selectObject(rod);
    ASSERT_TRUE(mEditor.run(Command::Delete));
    EXPECT_EQ(mReloader->renderer()->scene().desc().objects.size(), objects - 1);
    const asset::ImageData withoutRod = frame();
    EXPECT_GT(differingPixels(original, withoutRod), 20) << "the rod is gone from the frame";
    ASSERT_TRUE(mEditor.undo());
    EXPECT_EQ(differingPixels(frame(), original), 0) << "one undo step brings it back";
}

// Issue #38 defect 11: a new box spawned 4 m ahead at eye height and filled the view. New objects stand on the ground
// under the view's centre, sized to a tenth of their distance; above the horizon, at the target's distance.
TEST(ScenePlacement, NewObjectsStandOnTheGroundUnderTheViewSizedToIt) {
    describe::Camera view;
    view.position = {0.0f, 5.0f, 11.0f};
    view.target = {0.0f, 1.0f, 0.0f};
    const editor::SceneEditing::Placement p = editor::SceneEditing::placeInView(view);
    // The view's centre meets y = 0 at (0, 0, 11 - 5 * 11 / 4) = (0, 0, -2.75).
    EXPECT_NEAR(p.position.x, 0.0f, 1e-5f);
    EXPECT_NEAR(p.position.z, -2.75f, 1e-4f);
    const float distance = glm::length(glm::vec3(0.0f, 0.0f, -2.75f) - view.position);
    EXPECT_NEAR(p.scale, 0.1f * distance, 1e-4f);
    EXPECT_NEAR(p.position.y, 0.5f * p.scale, 1e-5f) << "standing on the ground";
    describe::Camera sky = view;
    sky.target = {0.0f, 9.0f, 0.0f};  // looking up: no ground under the centre
    const editor::SceneEditing::Placement q = editor::SceneEditing::placeInView(sky);
    EXPECT_NEAR(q.position.y, 0.5f * q.scale, 1e-5f);
    EXPECT_LT(q.position.z, 11.0f);
    EXPECT_LT(q.scale, 2.0f) << "not filling the view";
}

// Files dropped onto the window: a model inside the roots is added where the view looks (and named in the
// scene as the project names it), one outside the roots and a file that is no model are refused and named.
TEST_F(SceneEditorGl, DroppedModelsAreAddedAndOthersRefused) {
    const std::size_t objects = mReloader->renderer()->scene().desc().objects.size();
    const describe::Camera view = mReloader->renderer()->scene().desc().camera;
    const std::string inside = (fs::current_path() / "data/models/pastry.obj").string();
    const std::string outside = (fs::temp_directory_path() / "tessera_not_a_root" / "x.obj").string();
    EXPECT_EQ(mEditor.dropFiles({inside, outside, (mDir / "notes.txt").string()}, view), 1);
    const auto& now = mReloader->renderer()->scene().desc().objects;
    ASSERT_EQ(now.size(), objects + 1);
    EXPECT_EQ(now.back().mesh.kind, describe::MeshKind::Model);
    EXPECT_EQ(now.back().mesh.model, "data/models/pastry.obj");
    const glm::vec3 expected = view.position + glm::normalize(view.target - view.position) * 4.0f;
    EXPECT_LT(glm::length(now.back().transform.position - expected), 1e-4f);
    const auto message = mEditor.takeMessage();
    ASSERT_TRUE(message);
    EXPECT_TRUE(message->second);
    EXPECT_NE(message->first.find("notes.txt"), std::string::npos) << message->first;
    EXPECT_EQ(mEditor.history().size(), 1u) << "one step: the model that was added";
    ASSERT_TRUE(mEditor.undo());
    EXPECT_EQ(mReloader->renderer()->scene().desc().objects.size(), objects);
}

}  // namespace
}  // namespace tessera::testing
#endif
