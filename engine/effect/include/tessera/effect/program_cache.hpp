#pragma once
// Linked program binaries on disk (GL_ARB_get_program_binary), so a second start skips compiling and linking.
// Keyed by a hash of everything the driver sees: the full preprocessed text of every stage (includes and
// injected defines are in it, so an edited include or a hot reload changes the key) and the driver's
// identity (GL_VENDOR, GL_RENDERER, GL_VERSION). A stale, truncated or foreign file is ignored and
// replaced, never trusted. Drivers that offer no binary format (GL_NUM_PROGRAM_BINARY_FORMATS == 0) get a
// disabled cache that says why; building then behaves exactly as without a cache.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tessera::effect {

struct ProgramBinary {
    std::uint32_t format = 0;  // GLenum binaryFormat
    std::vector<std::uint8_t> data;
};

struct ProgramCacheStats {
    int hits = 0;
    int misses = 0;
    int stores = 0;
    int rejected = 0;  // files present but unusable (corrupt, truncated, other key, or refused by the driver)
};

class ProgramCache {
public:
    // `driver` identifies binaries' compatibility; `binaryFormats` is GL_NUM_PROGRAM_BINARY_FORMATS.
    ProgramCache(std::string directory, std::string driver, int binaryFormats);
    // Queries the current GL context for its identity and binary formats (the only part that calls GL).
    [[nodiscard]] static ProgramCache forCurrentContext(std::string directory);
    // $TESSERA_PROGRAM_CACHE, else $XDG_CACHE_HOME/tessera/programs, else ~/.cache/tessera/programs.
    [[nodiscard]] static std::string defaultDirectory();

    [[nodiscard]] bool enabled() const { return mEnabled; }
    // One line for logs: where the cache lives, or why it is off.
    [[nodiscard]] const std::string& status() const { return mStatus; }
    [[nodiscard]] const std::string& directory() const { return mDirectory; }
    [[nodiscard]] const ProgramCacheStats& stats() const { return mStats; }

    // 32 hex digits over the driver identity and each (stage index, preprocessed text).
    [[nodiscard]] std::string key(const std::vector<std::pair<int, std::string>>& stages) const;
    [[nodiscard]] std::string pathFor(const std::string& key) const;
    [[nodiscard]] std::optional<ProgramBinary> load(const std::string& key);
    bool store(const std::string& key, const ProgramBinary& binary);
    // A file the driver refused (glProgramBinary failed): counted and removed so it is rebuilt.
    void reject(const std::string& key);

private:
    std::string mDirectory;
    std::string mDriver;
    bool mEnabled = false;
    std::string mStatus;
    ProgramCacheStats mStats;
};

}  // namespace tessera::effect
