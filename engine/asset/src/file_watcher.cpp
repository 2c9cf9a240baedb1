#include "tessera/asset/file_watcher.hpp"

#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace tessera::asset {

namespace fs = std::filesystem;

namespace {
// Editors that save by rename produce IN_MOVED_TO (vim, VS Code, our own writeFileAtomically); in-place
// writers produce IN_CLOSE_WRITE. IN_MODIFY is left out on purpose: it fires per write() call, and waiting
// for the close is what keeps us from reading a half-written file.
constexpr std::uint32_t kMask = IN_CLOSE_WRITE | IN_MOVED_TO | IN_MOVED_FROM | IN_CREATE | IN_DELETE | IN_DELETE_SELF | IN_ONLYDIR;
// A file created but never closed (a hard link, a writer that hangs) is reported after this long anyway.
constexpr std::chrono::milliseconds kOpenTimeout{1000};

std::string joinPath(const std::string& folder, const char* name) {
    return (fs::path(folder) / name).lexically_normal().string();
}
}  // namespace

Result<std::unique_ptr<FileWatcher>> FileWatcher::create(const std::vector<std::string>& folders, FileWatcherOptions options) {
    using R = Result<std::unique_ptr<FileWatcher>>;
    const int fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (fd < 0) return R::failure({"inotify"}, std::string("inotify_init1 failed: ") + std::strerror(errno));
    std::unique_ptr<FileWatcher> watcher(new FileWatcher(fd, options));
    Diagnostics d;
    for (const std::string& folder : folders)
        if (!watcher->addTree(fs::path(folder).lexically_normal().string(), false))
            d.error({folder}, "cannot watch folder '" + folder + "': " + std::strerror(errno));
    if (d.hasErrors()) return d;
    return R(std::move(watcher));
}

FileWatcher::~FileWatcher() {
    if (mFd >= 0) ::close(mFd);
}

bool FileWatcher::addTree(const std::string& folder, bool reportFiles) {
    const int wd = inotify_add_watch(mFd, folder.c_str(), kMask);
    if (wd < 0) return false;
    mFolders[wd] = folder;
    std::error_code error;
    for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
        const fs::path& entry = it->path();
        if (it->is_symlink(error)) continue;
        if (it->is_directory(error)) (void)addTree(entry.lexically_normal().string(), reportFiles);
        // A folder moved or created under a watched one may already hold files before its watch exists.
        else if (reportFiles) record(entry.lexically_normal().string(), IN_CLOSE_WRITE);
    }
    return true;
}

void FileWatcher::record(const std::string& path, std::uint32_t mask) {
    const Clock::time_point now = Clock::now();
    mLastEvent = now;
    auto [it, inserted] = mPending.try_emplace(path);
    Pending& p = it->second;
    if (inserted) {
        p.first = now;
        p.createdInBatch = (mask & (IN_CREATE | IN_MOVED_TO)) != 0;
    }
    p.last = now;
    if (mask & IN_CREATE) p.open = true;
    if (mask & (IN_CLOSE_WRITE | IN_MOVED_TO | IN_DELETE | IN_MOVED_FROM)) p.open = false;
}

void FileWatcher::readEvents() {
    alignas(inotify_event) char buffer[16384];
    while (true) {
        const ssize_t length = ::read(mFd, buffer, sizeof buffer);
        if (length <= 0) return;  // EAGAIN: nothing more queued
        for (ssize_t offset = 0; offset < length;) {
            const auto* event = reinterpret_cast<const inotify_event*>(buffer + offset);
            offset += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
            if (event->mask & IN_Q_OVERFLOW) {
                mOverflow = true;
                mLastEvent = Clock::now();
                continue;
            }
            const auto folder = mFolders.find(event->wd);
            if (folder == mFolders.end()) continue;
            if (event->mask & IN_IGNORED) {  // the folder itself went away
                mFolders.erase(folder);
                continue;
            }
            if (event->len == 0) continue;
            const std::string path = joinPath(folder->second, event->name);
            if (event->mask & IN_ISDIR) {
                if (event->mask & (IN_CREATE | IN_MOVED_TO)) (void)addTree(path, true);
                continue;
            }
            record(path, event->mask);
        }
    }
}

bool FileWatcher::settled(Clock::time_point now) const {
    if (mOverflow) return now - mLastEvent >= mOptions.debounce;
    bool any = false;
    Clock::time_point oldest = now;
    for (const auto& [path, p] : mPending) {
        if (p.open && now - p.first < kOpenTimeout) continue;
        any = true;
        oldest = std::min(oldest, p.first);
    }
    return any && (now - mLastEvent >= mOptions.debounce || now - oldest >= mOptions.maxDelay);
}

FileChanges FileWatcher::flush(Clock::time_point now) {
    FileChanges out;
    out.overflow = mOverflow;
    mOverflow = false;
    for (auto it = mPending.begin(); it != mPending.end();) {
        const Pending& p = it->second;
        if (p.open && now - p.first < kOpenTimeout) {
            ++it;
            continue;
        }
        // The file's state now decides, not the event sequence: delete + create (rename-save) is a change.
        std::error_code error;
        const bool exists = fs::exists(it->first, error);
        if (exists) out.files.push_back({it->first, FileEvent::Changed});
        else if (!p.createdInBatch) out.files.push_back({it->first, FileEvent::Removed});
        it = mPending.erase(it);
    }
    return out;  // mPending is a std::map: already sorted by path
}

FileChanges FileWatcher::poll() {
    readEvents();
    const Clock::time_point now = Clock::now();
    if (!settled(now)) return {};
    return flush(now);
}

FileChanges FileWatcher::wait(std::chrono::milliseconds timeout) {
    const Clock::time_point end = Clock::now() + timeout;
    while (true) {
        FileChanges changes = poll();
        if (!changes.empty()) return changes;
        const Clock::time_point now = Clock::now();
        if (now >= end) return {};
        // Sleep until the kernel has news, the debounce may have expired, or the caller's time is up.
        Clock::time_point wake = end;
        if (!mPending.empty() || mOverflow) wake = std::min(wake, now + mOptions.debounce / 4 + std::chrono::milliseconds(1));
        const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(wake - now).count();
        pollfd descriptor{mFd, POLLIN, 0};
        (void)::poll(&descriptor, 1, static_cast<int>(std::max<long long>(1, ms)));
    }
}

}  // namespace tessera::asset
