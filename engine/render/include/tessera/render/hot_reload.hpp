#pragma once
// Hot reload: maps changed files to what was built from them and rebuilds exactly that, off to the side.
//   shader / include / effect descriptor -> that effect, in place (same address), when its material layout is
//                                           unchanged; materials keep their values and blocks
//   material file                        -> that material, in place (Library::reloadMaterial)
//   texture                              -> every cached copy of it, in place (TextureCache::reload)
//   scene / pipeline / model file, an effect whose parameters or material block layout changed
//                                        -> a whole new library and renderer, swapped in only if they load
// In-place rebuilds keep every address (materials, effects, textures), so render objects stay valid. A
// failure leaves the last good version drawing and is kept in problems() (shown by the UI, logged) until a
// later change fixes it. Nothing here ever writes a file.
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "tessera/asset/file_watcher.hpp"
#include "tessera/core/log.hpp"
#include "tessera/effect/library.hpp"
#include "tessera/render/renderer.hpp"

namespace tessera::render {

// One rebuild, for the UI's log and for tests.
struct ReloadRecord {
    std::string what;  // "effect data/effects/lit.effect.yaml", "texture ...", "scene (data/scenes/x.scene.yaml changed)"
    bool ok = true;
    double milliseconds = 0.0;
};

struct HotReloadOptions {
    asset::AssetRoots roots;
    describe::Capabilities capabilities;  // of the context (effect::capabilitiesOf)
    std::string scenePath;
    effect::ProgramCache* programCache = nullptr;  // handed to every library this creates; may be null
    int camera = -1;  // a model file viewed directly: which of its cameras (Renderer::create)
    // An effect reloaded in place takes over its unchanged linked programs (off: every variant compiles, the
    // comparison reload_bench --no-reuse makes).
    bool reusePrograms = true;
};

class HotReloader {
public:
    HotReloader(HotReloadOptions options, const Logger& logger);
    ~HotReloader();
    HotReloader(const HotReloader&) = delete;
    HotReloader& operator=(const HotReloader&) = delete;

    // Builds the library and renderer. On failure there is no renderer yet; problems() says why, and the next
    // change of any watched file tries again.
    bool load();
    // Rebuilds what depends on the changed files. Returns true when something live was replaced.
    bool apply(const asset::FileChanges& changes);
    // Takes the watcher's settled batch, if any, and applies it (never blocks).
    bool poll(asset::FileWatcher& watcher);

    // Null until the scene has loaded once. Replaced wholesale by scene-level rebuilds: fetch it every frame.
    [[nodiscard]] Renderer* renderer() { return mRenderer.get(); }
    [[nodiscard]] effect::Library* library() { return mLibrary.get(); }
    // The context's one state tracker: every renderer this reloader makes draws through it, and so do the
    // frames drawn before the first scene has loaded.
    [[nodiscard]] gl::StateTracker& state() { return mState; }
    // Everything still broken, one entry per thing (effect, material, texture, scene), with its diagnostics.
    [[nodiscard]] const std::map<std::string, Diagnostics>& problems() const { return mProblems; }
    // Records (diagnostics with errors) or clears (without) a problem found outside a reload, e.g. a switch
    // edited in the inspector whose variants did not build.
    void report(const std::string& what, const Diagnostics& diagnostics);
    [[nodiscard]] const std::vector<ReloadRecord>& history() const { return mHistory; }
    // Increments on every successful rebuild (in place or whole): material values were re-read from files.
    [[nodiscard]] std::uint64_t reloads() const { return mReloads; }
    // Increments when library and renderer were replaced: any pointer into the old ones is gone.
    [[nodiscard]] std::uint64_t generation() const { return mGeneration; }
    [[nodiscard]] const asset::AssetRoots& roots() const { return mOptions.roots; }
    // Linked programs an in-place effect reload took over unchanged (their sources and state were equal).
    [[nodiscard]] std::size_t reusedPrograms() const { return mReusedPrograms; }
    // The folders a watcher should watch for this reloader: the asset root's data/ and shaders/.
    [[nodiscard]] std::vector<std::string> watchFolders() const;

private:
    struct Plan {
        bool whole = false;
        std::string wholeReason;
        std::set<std::string> textures;   // resolved paths
        std::map<std::string, std::set<std::string>> effects;  // library key -> changed files feeding it
        std::set<std::string> materials;  // library keys
    };

    void planFile(const asset::FileChange& change, Plan& plan);
    void planEffect(const std::string& key, const std::string& changedPath, Plan& plan);
    void planRetries(Plan& plan);
    bool execute(const Plan& plan);
    bool rebuildWhole(const std::string& reason);
    bool reloadTexture(const std::string& path);
    enum class EffectReload { Swapped, Failed, NeedsWholeRebuild };
    EffectReload reloadEffect(const std::string& key, const std::set<std::string>& changedPaths);
    [[nodiscard]] bool shadowVariantsAffected(effect::Effect& live, const std::set<std::string>& changedPaths) const;
    bool reloadMaterial(const std::string& key);
    void record(const std::string& what, const std::string& problemKey, const Diagnostics& d, std::chrono::steady_clock::time_point start);
    [[nodiscard]] bool isSceneFile(const std::string& path) const;
    [[nodiscard]] std::string display(const std::string& path) const;

    HotReloadOptions mOptions;
    std::size_t mReusedPrograms = 0;
    const Logger& mLogger;
    gl::StateTracker mState;  // declared first: renderers hold a reference to it
    std::unique_ptr<effect::Library> mLibrary;
    std::unique_ptr<Renderer> mRenderer;
    // Keyed "scene", "effect K", "material K", "texture P". Each is retried with every later batch: the file
    // that fixes it may be one the live version never read (a new #include, a texture that appeared).
    std::map<std::string, Diagnostics> mProblems;
    std::vector<ReloadRecord> mHistory;
    std::uint64_t mReloads = 0;
    std::uint64_t mGeneration = 0;
};

// Canonical form used for every path comparison: absolute, symbolic links resolved where the file exists.
[[nodiscard]] std::string canonicalPath(const std::string& path);

}  // namespace tessera::render
