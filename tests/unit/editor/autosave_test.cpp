// Autosave side files (editor/autosave.hpp): found when newer than the scene, restored over it with the old
// text kept, gone after a save or a discard.
#include <gtest/gtest.h>

#include <filesystem>

#include "tessera/core/text.hpp"
#include "tessera/editor/autosave.hpp"

using namespace tessera;
namespace fs = std::filesystem;

TEST(Autosave, ASideFileNewerThanTheSceneIsOfferedAndRestoredOverIt) {
    const fs::path dir = fs::temp_directory_path() / "tessera_autosave_test";
    fs::remove_all(dir);
    fs::create_directories(dir / "scenes");
    const editor::Autosave autosave(dir / "config");
    const std::string scene = (dir / "scenes" / "a.scene.yaml").string();
    ASSERT_TRUE(writeFileAtomically(scene, "schema: scene/1\n# saved\n"));
    EXPECT_FALSE(autosave.pending(scene));
    // The side file is in the config folder, never beside the scene (the hot reload watches data/).
    EXPECT_EQ(autosave.sideFile(scene).parent_path(), dir / "config");
    EXPECT_NE(autosave.sideFile(scene), autosave.sideFile((dir / "other" / "a.scene.yaml").string())) << "same name, other folder";
    fs::last_write_time(scene, fs::file_time_type::clock::now() - std::chrono::seconds(10));
    ASSERT_TRUE(autosave.write(scene, "schema: scene/1\n# edited, not saved\n"));
    const auto pending = autosave.pending(scene);
    ASSERT_TRUE(pending);
    EXPECT_EQ(*pending, autosave.sideFile(scene));

    ASSERT_TRUE(autosave.restore(scene));
    EXPECT_EQ(readTextFile(scene).value_or(""), "schema: scene/1\n# edited, not saved\n");
    EXPECT_EQ(readTextFile(autosave.sideFile(scene).string() + ".before-restore").value_or(""), "schema: scene/1\n# saved\n");
    EXPECT_FALSE(autosave.pending(scene));
    EXPECT_FALSE(fs::exists(autosave.sideFile(scene)));

    // A scene saved after the side file was written: nothing to offer.
    ASSERT_TRUE(autosave.write(scene, "old edits\n"));
    fs::last_write_time(autosave.sideFile(scene), fs::file_time_type::clock::now() - std::chrono::seconds(10));
    EXPECT_FALSE(autosave.pending(scene));
    autosave.discard(scene);
    EXPECT_FALSE(fs::exists(autosave.sideFile(scene)));
    fs::remove_all(dir);
}
