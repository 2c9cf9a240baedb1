#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "tessera/asset/asset_roots.hpp"
#include "test_files.hpp"

namespace tessera::asset {
namespace {

namespace fs = std::filesystem;
using test::freshTempFolder;

// discover() reads $TESSERA_ROOT; clear it for the test and put back whatever the caller had.
class AssetRootsTest : public ::testing::Test {
protected:
    void SetUp() override {
        if (const char* value = std::getenv("TESSERA_ROOT")) mSaved = value;
        unsetenv("TESSERA_ROOT");
        mFolder = freshTempFolder();
        fs::create_directories(mFolder / "project" / "data" / "textures");
        fs::create_directories(mFolder / "project" / "shaders");
        fs::create_directories(mFolder / "project" / "game" / "deep");
        fs::create_directories(mFolder / "elsewhere");
    }
    void TearDown() override {
        if (mSaved) setenv("TESSERA_ROOT", mSaved->c_str(), 1);
        else unsetenv("TESSERA_ROOT");
    }
    fs::path mFolder;
    std::optional<std::string> mSaved;
};

TEST_F(AssetRootsTest, ResolveJoinsRelativePathsAndPassesAbsoluteOnes) {
    const AssetRoots roots((mFolder / "project").string());
    EXPECT_EQ(roots.root(), (mFolder / "project").string());
    EXPECT_EQ(roots.resolve("data/textures/white.png"), (mFolder / "project" / "data" / "textures" / "white.png").string());
    EXPECT_EQ(roots.resolve("data/./textures/../x.png"), (mFolder / "project" / "data" / "x.png").string());
    EXPECT_EQ(roots.resolve("/abs/file.png"), "/abs/file.png");
    EXPECT_EQ(roots.resolve(""), roots.root());
}

TEST_F(AssetRootsTest, RootIsNormalised) {
    const AssetRoots trailing((mFolder / "project").string() + "/");
    EXPECT_EQ(trailing.root(), (mFolder / "project").string());
    const AssetRoots dotted((mFolder / "project" / "data" / "..").string());
    EXPECT_EQ(dotted.root(), (mFolder / "project").string());
    EXPECT_TRUE(fs::path(AssetRoots("relative/root").root()).is_absolute());
}

TEST_F(AssetRootsTest, DisplayPrintsPathsBelowTheRootRelativeToIt) {
    const AssetRoots roots((mFolder / "project").string());
    EXPECT_EQ(roots.display(roots.resolve("data/effects/bloom.effect.yaml")), "data/effects/bloom.effect.yaml");
    EXPECT_EQ(roots.display("data/textures/white.png"), "data/textures/white.png");
    EXPECT_EQ(roots.display(roots.root()), ".");
    EXPECT_EQ(roots.display((mFolder / "elsewhere" / "a.png").string()), (mFolder / "elsewhere" / "a.png").string());
    // A sibling whose name starts with the root's name is not below the root.
    EXPECT_EQ(roots.display((mFolder / "project2" / "a.png").string()), (mFolder / "project2" / "a.png").string());
}

TEST_F(AssetRootsTest, DiscoverWalksUpToTheFolderHoldingDataAndShaders) {
    const auto found = AssetRoots::discover((mFolder / "project" / "game" / "deep").string());
    ASSERT_TRUE(found.has_value());
    EXPECT_EQ(found->root(), (mFolder / "project").string());
    const auto fromFile = AssetRoots::discover((mFolder / "project" / "data" / "textures" / "not_a_folder.png").string());
    ASSERT_TRUE(fromFile.has_value());
    EXPECT_EQ(fromFile->root(), (mFolder / "project").string());
    EXPECT_FALSE(AssetRoots::discover((mFolder / "elsewhere").string()).has_value());
}

TEST_F(AssetRootsTest, EnvironmentOverrideWins) {
    setenv("TESSERA_ROOT", (mFolder / "elsewhere").string().c_str(), 1);
    const auto found = AssetRoots::discover((mFolder / "project" / "game").string());
    ASSERT_TRUE(found.has_value());
    EXPECT_EQ(found->root(), (mFolder / "elsewhere").string());
    setenv("TESSERA_ROOT", (mFolder / "missing").string().c_str(), 1);
    EXPECT_FALSE(AssetRoots::discover((mFolder / "project").string()).has_value());
}

// Issue #39 case 9: containment was lexical, so a symbolic link inside the project that leads outside was followed
// (textures, models, environment images, `validate`). Now a path must be inside a root as written and as it really is.
TEST_F(AssetRootsTest, SymbolicLinksLeadingOutOfEveryRootAreOutside) {
    const fs::path project = mFolder / "project";
    test::writeFile(mFolder / "elsewhere" / "secret.txt", "not for the engine");
    test::writeFile(project / "data" / "textures" / "real.png", "x");
    fs::create_directory_symlink(mFolder / "elsewhere", project / "data" / "escape");
    fs::create_symlink(mFolder / "elsewhere" / "secret.txt", project / "data" / "textures" / "secret.png");
    fs::create_symlink(project / "data" / "textures" / "real.png", project / "data" / "textures" / "alias.png");
    AssetRoots roots(project.string());
    EXPECT_FALSE(roots.contains("data/escape/secret.txt")) << "a folder link out of the project";
    EXPECT_FALSE(roots.contains("data/textures/secret.png")) << "a file link out of the project";
    EXPECT_FALSE(roots.contains("data/escape/not_yet_written.png")) << "below a link out, even before the file exists";
    EXPECT_TRUE(roots.contains("data/textures/alias.png")) << "a link that stays inside";
    EXPECT_TRUE(roots.contains("data/textures/real.png"));
    EXPECT_TRUE(roots.contains("data/textures/new_file.png")) << "a file not written yet";
    EXPECT_FALSE(AssetRoots::inside((project / "data" / "escape" / "secret.txt").string(), (project / "data").string())) << "a model's folder too";
    EXPECT_TRUE(AssetRoots::inside((project / "data" / "textures" / "alias.png").string(), (project / "data").string()));
    // Allowing the link's target on purpose lets it through.
    roots.allow((mFolder / "elsewhere").string());
    EXPECT_TRUE(roots.contains("data/escape/secret.txt"));
    EXPECT_TRUE(roots.contains("data/textures/secret.png"));
}

}  // namespace
}  // namespace tessera::asset
