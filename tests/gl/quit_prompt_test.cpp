// Asking before quitting (ui/quit_prompt.hpp): what counts as unsaved, per file, and the modal itself driven
// through ImGui's input - it shows while there is unsaved work and each button gives its answer.
#if TESSERA_HAVE_UI
#include <gtest/gtest.h>

#include "imgui_frames.hpp"
#include "tessera/ui/quit_prompt.hpp"

namespace tessera::testing {
namespace {

TEST(QuitPrompt, UnsavedWorkListsEveryDirtyFileOnce) {
    editor::EditHistory history;
    ui::MaterialEdits edits;
    EXPECT_TRUE(ui::unsavedWork(history, edits).empty()) << "nothing edited: no prompt";
    int value = 0;
    auto set = [&](const int& v) { value = v; };
    history.change<int>("move ball", {}, 0, 1, set);
    history.change<int>("roughness", {}, 0, 1, set, "data/materials/brick.material.yaml");
    history.change<int>("bloom off", {}, 0, 1, set, "data/pipelines/forward.pipeline.yaml");
    EXPECT_EQ(ui::unsavedWork(history, edits),
              (std::vector<std::string>{"the scene", "data/materials/brick.material.yaml", "data/pipelines/forward.pipeline.yaml"}));
    history.markSaved();
    history.markSaved("data/pipelines/forward.pipeline.yaml");
    EXPECT_EQ(ui::unsavedWork(history, edits), (std::vector<std::string>{"data/materials/brick.material.yaml"}));
    ASSERT_TRUE(history.undo());  // the pipeline goes back before its save: unsaved again
    EXPECT_EQ(ui::unsavedWork(history, edits), (std::vector<std::string>{"data/materials/brick.material.yaml", "data/pipelines/forward.pipeline.yaml"}));
    // Edits the history no longer knows (it was cleared) still count: nothing unsaved is let go silently.
    history.clear();
    edits.recordTexture("data/materials/stone.material.yaml", "colorMap", "data/textures/brick_color.png");
    edits.recordTexture("data/models/car.glb#gltf:car:0", "baseColorTexture", "data/textures/brick_color.png");
    EXPECT_EQ(ui::unsavedWork(history, edits), (std::vector<std::string>{"data/materials/stone.material.yaml", "data/models/car.glb#gltf:car:0 (live only)"}));
}

TEST(QuitPrompt, TheModalShowsTheFilesAndAnswersWithTheButtonClicked) {
    for (const ui::QuitPrompt::Choice wanted : {ui::QuitPrompt::Choice::SaveAll, ui::QuitPrompt::Choice::Quit, ui::QuitPrompt::Choice::Cancel}) {
        ImGuiFrames frames;
        ui::QuitPrompt prompt;
        const std::vector<std::string> unsaved{"the scene", "data/materials/brick.material.yaml"};
        ui::QuitPrompt::Choice got = ui::QuitPrompt::Choice::None;
        bool open = false;
        auto frame = [&](const glm::vec2& mouse, bool down) {
            frames.frame(mouse, down, [&] {
                const ui::QuitPrompt::Choice c = prompt.draw(unsaved);
                if (c != ui::QuitPrompt::Choice::None) got = c;
                open = ImGui::IsPopupOpen("Unsaved edits");
            });
        };
        // Two frames for the modal to appear and lay out, then a click on the button.
        frame({0, 0}, false);
        frame({0, 0}, false);
        EXPECT_TRUE(open) << "the prompt shows while work is unsaved";
        EXPECT_EQ(got, ui::QuitPrompt::Choice::None) << "no answer without a click";
        const ImVec2 at = prompt.buttonCentre(wanted);
        ASSERT_GT(at.x, 0.0f);
        frame({at.x, at.y}, false);
        frame({at.x, at.y}, true);
        frame({at.x, at.y}, false);
        EXPECT_EQ(got, wanted);
    }
}

// Issue #38 defect 2: with only a model's material edited (a glTF opened on its own), "Save all and quit" saved nothing
// and quit, the edits lost without a word. Such edits are marked live only, and the prompt does not offer to save
// what cannot be saved; with a file beside them it offers to save the files.
TEST(QuitPrompt, EditsThatCannotBeSavedAreNotOfferedASave) {
    editor::EditHistory history;
    ui::MaterialEdits edits;
    int value = 0;
    auto set = [&](const int& v) { value = v; };
    history.change<int>("clearcoatRoughnessFactor", {}, 0, 1, set, "models/ClearCoatTest.gltf#gltf:ClearCoatTest:3");
    const std::vector<std::string> modelOnly = ui::unsavedWork(history, edits);
    ASSERT_EQ(modelOnly, (std::vector<std::string>{"models/ClearCoatTest.gltf#gltf:ClearCoatTest:3 (live only)"}));
    for (const bool withFile : {false, true}) {
        std::vector<std::string> unsaved = modelOnly;
        if (withFile) unsaved.push_back("data/materials/brick.material.yaml");
        ImGuiFrames frames;
        ui::QuitPrompt prompt;
        for (int f = 0; f < 3; ++f) frames.frame({0, 0}, false, [&] { (void)prompt.draw(unsaved); });
        EXPECT_GT(prompt.buttonCentre(ui::QuitPrompt::Choice::Quit).x, 0.0f);
        if (withFile) EXPECT_GT(prompt.buttonCentre(ui::QuitPrompt::Choice::SaveAll).x, 0.0f) << "the file can be saved";
        else EXPECT_EQ(prompt.buttonCentre(ui::QuitPrompt::Choice::SaveAll).x, 0.0f) << "nothing could be saved: no such button";
    }
}

}  // namespace
}  // namespace tessera::testing
#endif
