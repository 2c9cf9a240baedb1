// The file watcher on a real folder: editors' save patterns (in place, write-and-rename, backup-and-rename)
// each come out as one change of the file, bursts coalesce, deletes are reported, new folders are watched.
#include <chrono>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "tessera/asset/file_watcher.hpp"
#include "tessera/core/text.hpp"
#include "test_files.hpp"

namespace tessera::asset {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using test::freshTempFolder;
using test::writeFile;

// Generous: the machine running the tests may be busy; a settled batch normally arrives ~30 ms after the last event.
constexpr auto kWait = 2000ms;

class FileWatcherTest : public ::testing::Test {
protected:
    void SetUp() override {
        mFolder = fs::path(freshTempFolder()).lexically_normal();
        fs::create_directories(mFolder / "shaders" / "include");
        writeFile(mFolder / "shaders" / "a.frag", "void main() {}\n");
        auto watcher = FileWatcher::create({mFolder.string()});
        ASSERT_TRUE(watcher.ok()) << watcher.diagnostics().str();
        mWatcher = watcher.take();
    }
    std::string path(const std::string& relative) const { return (mFolder / relative).lexically_normal().string(); }

    fs::path mFolder;
    std::unique_ptr<FileWatcher> mWatcher;
};

TEST_F(FileWatcherTest, WatchesEveryFolderBelowTheRoot) { EXPECT_EQ(mWatcher->watchedFolders(), 3u); }

TEST_F(FileWatcherTest, NothingHappensNothingIsReported) {
    EXPECT_TRUE(mWatcher->poll().empty());
    EXPECT_TRUE(mWatcher->wait(100ms).empty());
}

TEST_F(FileWatcherTest, InPlaceWriteIsOneChange) {
    writeFile(mFolder / "shaders" / "a.frag", "void main() { }\n");
    const FileChanges changes = mWatcher->wait(kWait);
    ASSERT_EQ(changes.files.size(), 1u);
    EXPECT_EQ(changes.files[0], (FileChange{path("shaders/a.frag"), FileEvent::Changed}));
    EXPECT_FALSE(changes.overflow);
}

TEST_F(FileWatcherTest, BurstOfWritesCoalescesIntoOneChange) {
    for (int i = 0; i < 20; ++i) writeFile(mFolder / "shaders" / "a.frag", "// save " + std::to_string(i) + "\n");
    const FileChanges changes = mWatcher->wait(kWait);
    ASSERT_EQ(changes.files.size(), 1u);
    EXPECT_EQ(changes.files[0].path, path("shaders/a.frag"));
    EXPECT_TRUE(mWatcher->wait(150ms).empty()) << "the burst was reported more than once";
}

TEST_F(FileWatcherTest, WriteThenRenameReportsOnlyTheTarget) {
    // writeFileAtomically: a temporary next to the file, renamed over it. The temporary is never reported.
    ASSERT_TRUE(writeFileAtomically(path("shaders/a.frag"), "// atomically\n"));
    const FileChanges changes = mWatcher->wait(kWait);
    ASSERT_EQ(changes.files.size(), 1u);
    EXPECT_EQ(changes.files[0], (FileChange{path("shaders/a.frag"), FileEvent::Changed}));
}

TEST_F(FileWatcherTest, BackupAndRenameSaveIsAChangeNotADelete) {
    // vim's default: rename the file to a backup, write a new file under the old name, delete the backup.
    fs::rename(mFolder / "shaders" / "a.frag", mFolder / "shaders" / "a.frag~");
    writeFile(mFolder / "shaders" / "a.frag", "// new contents\n");
    fs::remove(mFolder / "shaders" / "a.frag~");
    const FileChanges changes = mWatcher->wait(kWait);
    // The backup appeared and went within the burst: as transient as a temporary, so not reported.
    ASSERT_EQ(changes.files.size(), 1u);
    EXPECT_EQ(changes.files[0], (FileChange{path("shaders/a.frag"), FileEvent::Changed}));
}

TEST_F(FileWatcherTest, TemporaryCreatedAndDeletedInOneBurstIsNotReported) {
    writeFile(mFolder / "shaders" / "scratch.tmp", "x");
    fs::remove(mFolder / "shaders" / "scratch.tmp");
    writeFile(mFolder / "shaders" / "a.frag", "// real change\n");
    const FileChanges changes = mWatcher->wait(kWait);
    ASSERT_EQ(changes.files.size(), 1u);
    EXPECT_EQ(changes.files[0].path, path("shaders/a.frag"));
}

TEST_F(FileWatcherTest, DeleteIsReported) {
    fs::remove(mFolder / "shaders" / "a.frag");
    const FileChanges changes = mWatcher->wait(kWait);
    ASSERT_EQ(changes.files.size(), 1u);
    EXPECT_EQ(changes.files[0], (FileChange{path("shaders/a.frag"), FileEvent::Removed}));
}

TEST_F(FileWatcherTest, SeveralFilesOfOneSaveAllComeInOneSortedBatch) {
    writeFile(mFolder / "shaders" / "include" / "common.glsl", "// common\n");
    writeFile(mFolder / "shaders" / "a.frag", "// a\n");
    writeFile(mFolder / "b.yaml", "b: 1\n");
    const FileChanges changes = mWatcher->wait(kWait);
    ASSERT_EQ(changes.files.size(), 3u);
    EXPECT_EQ(changes.files[0].path, path("b.yaml"));
    EXPECT_EQ(changes.files[1].path, path("shaders/a.frag"));
    EXPECT_EQ(changes.files[2].path, path("shaders/include/common.glsl"));
}

TEST_F(FileWatcherTest, SeparateSavesAreSeparateBatches) {
    writeFile(mFolder / "shaders" / "a.frag", "// first\n");
    ASSERT_EQ(mWatcher->wait(kWait).files.size(), 1u);
    writeFile(mFolder / "shaders" / "a.frag", "// second\n");
    const FileChanges second = mWatcher->wait(kWait);
    ASSERT_EQ(second.files.size(), 1u);
    EXPECT_EQ(second.files[0].path, path("shaders/a.frag"));
}

TEST_F(FileWatcherTest, NewFoldersAreWatchedAndTheirFilesReported) {
    fs::create_directories(mFolder / "data" / "new");
    // Give the watcher a chance to add the new folder before the file appears in it, as an editor would;
    // a file written before the watch exists is found by the scan of the new folder instead.
    std::this_thread::sleep_for(20ms);
    (void)mWatcher->poll();
    writeFile(mFolder / "data" / "new" / "x.material.yaml", "schema: material/1\n");
    const FileChanges changes = mWatcher->wait(kWait);
    ASSERT_EQ(changes.files.size(), 1u);
    EXPECT_EQ(changes.files[0], (FileChange{path("data/new/x.material.yaml"), FileEvent::Changed}));
    EXPECT_EQ(mWatcher->watchedFolders(), 5u);
}

TEST_F(FileWatcherTest, AFolderMovedInWithFilesReportsThem) {
    const fs::path outside = mFolder.parent_path() / (mFolder.filename().string() + ".outside");
    fs::remove_all(outside);
    writeFile(outside / "moved.glsl", "// moved in\n");
    fs::rename(outside, mFolder / "shaders" / "moved");
    const FileChanges changes = mWatcher->wait(kWait);
    ASSERT_EQ(changes.files.size(), 1u);
    EXPECT_EQ(changes.files[0], (FileChange{path("shaders/moved/moved.glsl"), FileEvent::Changed}));
}

TEST_F(FileWatcherTest, SteadyStreamStillReportsWithinTheMaximumDelay) {
    // Saves every 10 ms never leave a 30 ms quiet gap; the batch must still come out after ~250 ms.
    const auto start = std::chrono::steady_clock::now();
    FileChanges changes;
    for (int i = 0; i < 200 && changes.empty(); ++i) {
        writeFile(mFolder / "shaders" / "a.frag", "// " + std::to_string(i) + "\n");
        std::this_thread::sleep_for(10ms);
        changes = mWatcher->poll();
    }
    ASSERT_EQ(changes.files.size(), 1u);
    EXPECT_LT(std::chrono::steady_clock::now() - start, 1500ms);
}

TEST_F(FileWatcherTest, MissingFolderIsAnError) {
    auto watcher = FileWatcher::create({path("does/not/exist")});
    ASSERT_FALSE(watcher.ok());
    EXPECT_TRUE(watcher.diagnostics().contains("cannot watch folder")) << watcher.diagnostics().str();
}

}  // namespace
}  // namespace tessera::asset
