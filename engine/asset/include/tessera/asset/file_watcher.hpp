#pragma once
// Watches folders (recursively) for files that were written, replaced or deleted, and reports them in
// settled batches: an editor's save is several events (write a temporary, rename it over the file, maybe
// a backup), and a "save all" touches several files, so events are coalesced until the folders have been
// quiet for a short debounce. Linux inotify; no polling of file times.
#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "tessera/core/result.hpp"

namespace tessera::asset {

enum class FileEvent { Changed, Removed };

struct FileChange {
    std::string path;  // the watched folder's path joined with the file's name, lexically normal
    FileEvent event = FileEvent::Changed;
    bool operator==(const FileChange&) const = default;
};

struct FileChanges {
    std::vector<FileChange> files;  // sorted by path, one entry per file
    // The kernel dropped events (queue overflow): anything may have changed.
    bool overflow = false;
    [[nodiscard]] bool empty() const { return files.empty() && !overflow; }
};

struct FileWatcherOptions {
    // A batch is reported once no event has arrived for this long...
    std::chrono::milliseconds debounce{30};
    // ...or once its oldest event is this old, so a steady stream of saves still gets through.
    std::chrono::milliseconds maxDelay{250};
};

class FileWatcher {
public:
    using Clock = std::chrono::steady_clock;

    // Watches every folder below each of `folders` (symbolic links to folders are not followed below the
    // top level, so a link cycle cannot make the watch list endless).
    [[nodiscard]] static Result<std::unique_ptr<FileWatcher>> create(const std::vector<std::string>& folders,
                                                                   FileWatcherOptions options = {});
    ~FileWatcher();
    FileWatcher(const FileWatcher&) = delete;
    FileWatcher& operator=(const FileWatcher&) = delete;

    // Never blocks: reads what the kernel has queued and returns a batch when one has settled.
    [[nodiscard]] FileChanges poll();
    // Blocks up to `timeout` for a settled batch (tests and tools); empty when none came.
    [[nodiscard]] FileChanges wait(std::chrono::milliseconds timeout);
    [[nodiscard]] std::size_t watchedFolders() const { return mFolders.size(); }

private:
    struct Pending {
        Clock::time_point first;
        Clock::time_point last;
        bool createdInBatch = false;  // first event made it: a temporary that is gone again is not reported
        bool open = false;            // created but not closed yet: its contents may still be arriving
    };

    FileWatcher(int fd, FileWatcherOptions options) : mFd(fd), mOptions(options) {}
    bool addTree(const std::string& folder, bool reportFiles);
    void readEvents();
    void record(const std::string& path, std::uint32_t mask);
    [[nodiscard]] bool settled(Clock::time_point now) const;
    [[nodiscard]] FileChanges flush(Clock::time_point now);

    int mFd = -1;
    FileWatcherOptions mOptions;
    std::unordered_map<int, std::string> mFolders;  // watch descriptor -> folder
    std::map<std::string, Pending> mPending;
    Clock::time_point mLastEvent{};
    bool mOverflow = false;
};

}  // namespace tessera::asset
