// Undo/redo (editor/edit_history.hpp): exact round trips, drags merged into one step, "unsaved" exact.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "tessera/editor/edit_history.hpp"

using tessera::editor::EditHistory;

namespace {

// A value edited as the UI edits it: changed first, then recorded.
struct Model {
    glm::vec3 position{0.0f};
    float power = 1.0f;
    std::vector<int> items{1, 2, 3};
};

void move(EditHistory& h, Model& m, glm::vec3 to, const std::string& key = "object 0 position") {
    const glm::vec3 before = m.position;
    m.position = to;
    h.change<glm::vec3>("move", key, before, to, [&m](const glm::vec3& v) { m.position = v; });
}

}  // namespace

TEST(EditHistory, UndoAndRedoRestoreEveryStateExactly) {
    EditHistory h;
    Model m;
    move(h, m, {1, 2, 3});
    const float before = m.power;
    m.power = 4.5f;
    h.change<float>("power", "light 0 power", before, 4.5f, [&m](const float& v) { m.power = v; });
    const std::vector<int> items = m.items;
    m.items.erase(m.items.begin() + 1);
    h.record("delete item", [&m, items] { m.items = items; }, [&m] { m.items.erase(m.items.begin() + 1); });
    ASSERT_EQ(h.size(), 3u);
    EXPECT_EQ(h.undoLabel(), "delete item");

    ASSERT_TRUE(h.undo());
    EXPECT_EQ(m.items, (std::vector<int>{1, 2, 3}));
    ASSERT_TRUE(h.undo());
    EXPECT_EQ(m.power, 1.0f);
    ASSERT_TRUE(h.undo());
    EXPECT_EQ(m.position, glm::vec3(0.0f));
    EXPECT_FALSE(h.undo());
    EXPECT_EQ(h.redoLabel(), "move");
    while (h.redo()) {}
    EXPECT_EQ(m.position, glm::vec3(1, 2, 3));
    EXPECT_EQ(m.power, 4.5f);
    EXPECT_EQ(m.items, (std::vector<int>{1, 3}));
    // A new edit after an undo drops what could have been redone: the delete is undone and then gone.
    ASSERT_TRUE(h.undo());
    EXPECT_EQ(m.items, (std::vector<int>{1, 2, 3}));
    move(h, m, {7, 7, 7});
    EXPECT_FALSE(h.canRedo());
    EXPECT_EQ(h.size(), 3u);
    EXPECT_EQ(h.undoLabel(), "move");
    ASSERT_TRUE(h.undo());
    EXPECT_EQ(m.position, glm::vec3(1, 2, 3));
    EXPECT_EQ(m.items, (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(h.redoLabel(), "move");
}

TEST(EditHistory, ADragIsOneStepUntilItIsReleased) {
    EditHistory h;
    Model m;
    for (int frame = 1; frame <= 30; ++frame) move(h, m, {0.1f * static_cast<float>(frame), 0, 0});
    EXPECT_EQ(h.size(), 1u);
    h.closeMerge();  // released
    for (int frame = 1; frame <= 5; ++frame) move(h, m, {3.0f, static_cast<float>(frame), 0});
    EXPECT_EQ(h.size(), 2u);
    // Another value in between starts its own step even without a release.
    move(h, m, {9, 9, 9}, "object 1 position");
    EXPECT_EQ(h.size(), 3u);
    ASSERT_TRUE(h.undo());
    ASSERT_TRUE(h.undo());
    EXPECT_EQ(m.position, glm::vec3(0.1f * 30.0f, 0, 0));
    ASSERT_TRUE(h.undo());
    EXPECT_EQ(m.position, glm::vec3(0.0f));
    // After an undo the top step is closed: the next drag does not merge into the undone one.
    move(h, m, {1, 0, 0});
    move(h, m, {2, 0, 0});
    EXPECT_EQ(h.size(), 1u);
    ASSERT_TRUE(h.undo());
    EXPECT_EQ(m.position, glm::vec3(0.0f));
}

TEST(EditHistory, UnsavedMeansDifferentFromWhatWasSaved) {
    EditHistory h;
    Model m;
    EXPECT_FALSE(h.dirty());
    move(h, m, {1, 0, 0});
    EXPECT_TRUE(h.dirty());
    h.markSaved();
    EXPECT_FALSE(h.dirty());
    move(h, m, {2, 0, 0});  // merges into the saved step: still a different state
    EXPECT_TRUE(h.dirty());
    h.closeMerge();
    h.markSaved();
    move(h, m, {3, 0, 0}, "other");
    EXPECT_TRUE(h.dirty());
    ASSERT_TRUE(h.undo());
    EXPECT_FALSE(h.dirty());  // back where it was saved
    ASSERT_TRUE(h.undo());
    EXPECT_TRUE(h.dirty());
    ASSERT_TRUE(h.redo());
    EXPECT_FALSE(h.dirty());
}

// One history for every file the editor changes, "unsaved" per file: a material's edits and undos leave the
// scene's state alone, and saving one file does not mark the other saved.
TEST(EditHistory, UnsavedIsPerDocument) {
    EditHistory h;
    float roughness = 0.5f;
    bool bloom = true;
    Model m;
    move(h, m, {1, 0, 0});
    h.closeMerge();
    h.change<float>("roughness", "brick#roughness", 0.5f, 0.2f, [&](const float& v) { roughness = v; }, "data/materials/brick.material.yaml");
    roughness = 0.2f;
    h.record("bloom off", [&] { bloom = true; }, [&] { bloom = false; }, "data/pipelines/forward.pipeline.yaml");
    bloom = false;
    EXPECT_TRUE(h.dirty());
    EXPECT_TRUE(h.dirty("data/materials/brick.material.yaml"));
    EXPECT_TRUE(h.dirty("data/pipelines/forward.pipeline.yaml"));
    EXPECT_FALSE(h.dirty("data/materials/other.material.yaml"));
    EXPECT_EQ(h.documents(), (std::vector<std::string>{"", "data/materials/brick.material.yaml", "data/pipelines/forward.pipeline.yaml"}));
    h.markSaved("data/materials/brick.material.yaml");
    EXPECT_FALSE(h.dirty("data/materials/brick.material.yaml"));
    EXPECT_TRUE(h.dirty()) << "saving the material does not save the scene";
    h.markSaved();
    EXPECT_FALSE(h.dirty());
    // Undoing the pipeline's step: only the pipeline goes back to its file's state.
    ASSERT_TRUE(h.undo());
    EXPECT_TRUE(bloom);
    EXPECT_FALSE(h.dirty("data/pipelines/forward.pipeline.yaml"));
    EXPECT_FALSE(h.dirty("data/materials/brick.material.yaml"));
    EXPECT_FALSE(h.dirty());
    // Undoing the material's saved step: it now differs from its file, the scene still does not.
    ASSERT_TRUE(h.undo());
    EXPECT_EQ(roughness, 0.5f);
    EXPECT_TRUE(h.dirty("data/materials/brick.material.yaml"));
    EXPECT_FALSE(h.dirty());
    ASSERT_TRUE(h.undo());
    EXPECT_TRUE(h.dirty()) << "the scene is back before its saved state";
    ASSERT_TRUE(h.redo());
    ASSERT_TRUE(h.redo());
    EXPECT_FALSE(h.dirty());
    EXPECT_FALSE(h.dirty("data/materials/brick.material.yaml"));
    EXPECT_EQ(roughness, 0.2f);
}
