#include <algorithm>
#include "tessera/render/hot_reload.hpp"

#include "tessera/core/clock.hpp"
#include <cctype>
#include <filesystem>
#include <system_error>

#include "tessera/core/text.hpp"
#include "tessera/describe/document_resolve.hpp"
#include "tessera/describe/effect_parser.hpp"

namespace tessera::render {

using namespace describe;  // the descriptions this module builds from

namespace fs = std::filesystem;

namespace {
constexpr std::size_t kHistoryLength = 64;


bool hasExtension(const std::string& path, std::initializer_list<const char*> extensions) {
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const char* e : extensions)
        if (ext == e) return true;
    return false;
}

bool isImage(const std::string& path) { return hasExtension(path, {".png", ".jpg", ".jpeg", ".tga", ".bmp", ".hdr", ".psd", ".gif", ".pnm", ".pgm", ".ppm"}); }
bool isDescriptor(const std::string& path) { return hasExtension(path, {".yaml", ".yml", ".json"}); }
bool isModelFile(const std::string& path) { return hasExtension(path, {".obj", ".mtl", ".gltf", ".glb", ".bin", ".fbx", ".dae", ".ply"}); }

// Pipeline passes and model files make materials that no material file describes (their keys carry a '#'):
// Library::reloadMaterial cannot rebuild those, so anything they depend on rebuilds the whole renderer.
bool isFileMaterial(const std::string& key) { return key.find('#') == std::string::npos; }

// What must not change for an effect to be swapped under live materials and render objects: the parameter
// list (materials' value and texture slots follow it) and the geometry contract (meshes were built for it).
std::string signature(const describe::EffectDesc& desc) {
    std::string s = std::to_string(static_cast<int>(desc.kind)) + "|" + std::to_string(desc.patchVertices) + "|" +
                    std::to_string(desc.tessellated()) + "|" + std::to_string(desc.animated);
    for (const describe::ParameterDesc& p : desc.parameters)
        s += ";" + p.name + ":" + describe::paramTypeKey(p.type) + "[" + std::to_string(p.arraySize) + "]" + p.define;
    return s;
}
// Materials keep their uniform block (sized and filled from the slots) and texture units across a swap.
bool sameMaterialLayout(const effect::Effect& a, const effect::Effect& b) {
    if (signature(a.desc()) != signature(b.desc()) || a.materialBlockSize() != b.materialBlockSize() ||
        a.engineTextureUnitBase() != b.engineTextureUnitBase() || a.slots().size() != b.slots().size())
        return false;
    for (std::size_t i = 0; i < a.slots().size(); ++i) {
        const effect::ParameterSlot& x = a.slots()[i];
        const effect::ParameterSlot& y = b.slots()[i];
        if (x.name != y.name || x.type != y.type || x.offset != y.offset || x.matrixStride != y.matrixStride ||
            x.arrayStride != y.arrayStride || x.arraySize != y.arraySize || x.textureUnit != y.textureUnit)
            return false;
    }
    return true;
}
}  // namespace

std::string canonicalPath(const std::string& path) {
    std::error_code error;
    fs::path absolute = fs::absolute(path, error);
    if (error) absolute = path;
    fs::path canonical = fs::weakly_canonical(absolute, error);
    return (error ? absolute : canonical).lexically_normal().string();
}

HotReloader::HotReloader(HotReloadOptions options, const Logger& logger) : mOptions(std::move(options)), mLogger(logger) {}

// The renderer points into the library: it goes first.
HotReloader::~HotReloader() { mRenderer.reset(); }

std::vector<std::string> HotReloader::watchFolders() const {
    std::vector<std::string> folders;
    for (const char* name : {"data", "shaders"}) {
        std::error_code error;
        const std::string folder = mOptions.roots.resolve(name);
        if (fs::is_directory(folder, error)) folders.push_back(folder);
    }
    // A model (or a scene) kept elsewhere, e.g. a .glb viewed from the downloads folder: its own folder too.
    std::vector<std::string> files{mOptions.roots.resolve(mOptions.scenePath)};
    if (mRenderer) files.insert(files.end(), mRenderer->scene().files().begin(), mRenderer->scene().files().end());
    for (const std::string& file : files) {
        const std::string folder = fs::path(canonicalPath(file)).parent_path().string();
        const bool covered = std::any_of(folders.begin(), folders.end(), [&](const std::string& f) {
            const std::string watched = canonicalPath(f);
            return folder == watched || folder.rfind(watched + "/", 0) == 0;
        });
        std::error_code error;
        if (!covered && fs::is_directory(folder, error)) folders.push_back(folder);
    }
    return folders;
}

std::string HotReloader::display(const std::string& path) const { return mOptions.roots.display(path); }

bool HotReloader::load() { return rebuildWhole("first load"); }

bool HotReloader::poll(asset::FileWatcher& watcher) {
    const asset::FileChanges changes = watcher.poll();
    if (changes.empty()) return false;
    return apply(changes);
}

bool HotReloader::apply(const asset::FileChanges& changes) {
    if (changes.empty()) return false;
    Plan plan;
    if (changes.overflow) {
        plan.whole = true;
        plan.wholeReason = "file events were lost (inotify queue overflow)";
    }
    for (const asset::FileChange& change : changes.files) planFile(change, plan);
    planRetries(plan);
    return execute(plan);
}

bool HotReloader::isSceneFile(const std::string& path) const {
    auto same = [&](const std::string& p) { return !p.empty() && canonicalPath(mOptions.roots.resolve(p)) == path; };
    if (same(mOptions.scenePath)) return true;
    if (!mRenderer) return false;
    // What the renderer read to build the scene: pipeline, environment image, model files and their buffers.
    for (const std::string& file : mRenderer->scene().files())
        if (canonicalPath(file) == path) return true;
    for (const describe::Object& o : mRenderer->scene().desc().objects) {
        const std::string& model = o.model ? o.model->file : std::string();
        if (model.empty()) continue;
        // Companions of a model (an .mtl, a buffer Assimp found) sit next to it and share nothing we could
        // match on besides the folder.
        const std::string folder = fs::path(canonicalPath(mOptions.roots.resolve(model))).parent_path().string();
        if (isModelFile(path) && fs::path(path).parent_path().string() == folder) return true;
    }
    return false;
}

void HotReloader::planFile(const asset::FileChange& change, Plan& plan) {
    const std::string path = canonicalPath(change.path);
    if (!mRenderer || !mLibrary) {
        plan.whole = true;
        plan.wholeReason = display(path) + " changed; the scene has not loaded yet";
        return;
    }
    if (isSceneFile(path)) {
        plan.whole = true;
        plan.wholeReason = display(path) + (change.event == asset::FileEvent::Removed ? " was removed" : " changed");
        return;
    }
    if (isImage(path)) {
        plan.textures.insert(path);
        return;
    }
    bool matched = false;
    for (const auto& [key, fx] : mLibrary->effects())
        for (const std::string& dependency : fx->dependencies())
            if (canonicalPath(dependency) == path) {
                planEffect(key, path, plan);
                matched = true;
                break;
            }
    for (const auto& [key, material] : mLibrary->materials()) {
        if (!isFileMaterial(key)) {
            // A model's derived material is re-made from its base material file only by a whole rebuild.
            const std::string base = key.substr(0, key.find('#'));
            if (key.find("#model:") != std::string::npos && canonicalPath(mOptions.roots.resolve(base)) == path) {
                plan.whole = true;
                plan.wholeReason = display(path) + " changed (a model's material is based on it)";
                matched = true;
            }
            continue;
        }
        if (canonicalPath(mOptions.roots.resolve(key)) == path) {
            plan.materials.insert(key);
            matched = true;
        }
    }
    if (matched || !isDescriptor(path)) return;
    // Possibly a base file that materials `extends`: resolve each file material's chain to find out.
    for (const auto& [key, material] : mLibrary->materials()) {
        if (!isFileMaterial(key)) continue;
        auto chain = describe::loadResolvedDocument(mOptions.roots.resolve(key), key, "material", mOptions.roots);
        if (!chain) continue;
        for (const std::string& file : chain->files)
            if (canonicalPath(file) == path) plan.materials.insert(key);
    }
}

void HotReloader::planEffect(const std::string& key, const std::string& changedPath, Plan& plan) {
    const effect::Effect* live = mLibrary->effects().at(key).get();
    // Parse only (no GL) first: a changed parameter list cannot be swapped under live materials, and there is
    // no point compiling it to find that out.
    auto desc = describe::loadEffect(key, mOptions.roots, mOptions.capabilities);
    if (desc && signature(*desc) != signature(live->desc())) {
        plan.whole = true;
        plan.wholeReason = "effect " + key + " changed its parameters or geometry";
        return;
    }
    plan.effects[key].insert(changedPath);  // a parse error is reported by the reload itself
}

void HotReloader::planRetries(Plan& plan) {
    for (const auto& [key, diagnostics] : mProblems) {
        if (key == "scene") {
            plan.whole = true;
            if (plan.wholeReason.empty()) plan.wholeReason = "retrying the scene after an error";
        } else if (startsWith(key, "effect ") && mLibrary && mLibrary->effects().count(key.substr(7))) {
            (void)plan.effects[key.substr(7)];  // no path: treated as "anything may have changed"
        } else if (startsWith(key, "material ") && mLibrary && mLibrary->materials().count(key.substr(9))) {
            plan.materials.insert(key.substr(9));
        } else if (startsWith(key, "texture ")) {
            plan.textures.insert(mOptions.roots.resolve(key.substr(8)));
        }
    }
}

bool HotReloader::execute(const Plan& plan) {
    if (plan.whole) return rebuildWhole(plan.wholeReason);
    bool changed = false;
    std::set<std::string> materials = plan.materials;
    for (const std::string& texture : plan.textures) {
        if (reloadTexture(texture)) {
            changed = true;
            continue;
        }
        // Not cached: materials naming it show the fallback because it was missing when they loaded.
        for (const auto& [key, material] : mLibrary->materials())
            for (const describe::ParameterDesc& p : material->effect().desc().parameters)
                if (describe::isTexture(p.type) && !mLibrary->textures().isBuiltin(material->texturePath(p.name)) &&
                    canonicalPath(mOptions.roots.resolve(material->texturePath(p.name))) == texture) {
                    if (!isFileMaterial(key)) return rebuildWhole(display(texture) + " appeared (a model uses it)");
                    materials.insert(key);
                }
    }
    for (const auto& [key, paths] : plan.effects) {
        const EffectReload result = reloadEffect(key, paths);
        if (result == EffectReload::NeedsWholeRebuild) return rebuildWhole("effect " + key + " changed its material block layout");
        changed = result == EffectReload::Swapped || changed;
    }
    for (const std::string& key : materials) changed = reloadMaterial(key) || changed;
    if (!plan.textures.empty() || !plan.effects.empty() || !materials.empty()) ++mReloads;
    return changed;
}

void HotReloader::record(const std::string& what, const std::string& problemKey, const Diagnostics& d,
                         std::chrono::steady_clock::time_point start) {
    const ReloadRecord r{what, !d.hasErrors(), millisecondsSince(start)};
    if (r.ok) {
        mProblems.erase(problemKey);
        mLogger.info("reloaded " + what + " in " + std::to_string(static_cast<int>(r.milliseconds + 0.5)) + " ms");
        if (!d.empty()) mLogger.warning(d.str());
    } else {
        mProblems[problemKey] = d;
        mLogger.error("reloading " + what + " failed; the last good version stays:\n" + d.str());
    }
    mHistory.push_back(r);
    if (mHistory.size() > kHistoryLength) mHistory.erase(mHistory.begin());
}

bool HotReloader::reloadTexture(const std::string& path) {
    const auto start = std::chrono::steady_clock::now();
    Diagnostics d;
    const int entries = mLibrary->textures().reload(path, d);
    if (entries == 0) return false;
    record("texture " + display(path), "texture " + display(path), d, start);
    return true;
}

HotReloader::EffectReload HotReloader::reloadEffect(const std::string& key, const std::set<std::string>& changedPaths) {
    const auto start = std::chrono::steady_clock::now();
    auto found = mLibrary->effect(key);  // already loaded: no build, just the live object
    effect::Effect* live = *found;
    auto loaded = effect::Effect::load(key, {mOptions.roots, mOptions.capabilities, mLibrary->programCache(), mOptions.reusePrograms ? live : nullptr});
    Diagnostics d = loaded.diagnostics();
    if (!loaded) {
        record("effect " + key, "effect " + key, d, start);
        return EffectReload::Failed;
    }
    std::unique_ptr<effect::Effect> fresh = loaded.take();
    if (!sameMaterialLayout(*live, *fresh)) return EffectReload::NeedsWholeRebuild;
    // Every variant the live materials draw with (their define switches), compiled before anything is
    // swapped: a switch combination that fails to compile must not replace a working one.
    for (const auto& [materialKey, material] : mLibrary->materials())
        if (&material->effect() == live)
            for (describe::PassKind pass : describe::variantsOf(fresh->desc()))
                if (!describe::isBuiltOnDemand(pass)) (void)fresh->program(pass, material->switches(), d);
    if (d.hasErrors()) {
        record("effect " + key, "effect " + key, d, start);
        return EffectReload::Failed;
    }
    const bool shadowsStale = shadowVariantsAffected(*live, changedPaths);
    // Same address, new contents: materials, render objects and pipeline passes keep their pointers, and
    // since the material layout is unchanged their blocks, values (and unsaved edits) stay valid.
    fresh->forgetPrevious();
    mReusedPrograms += fresh->reusedProgramCount();
    *live = std::move(*fresh);
    if (shadowsStale) mRenderer->scene().invalidateShadows();
    record("effect " + key, "effect " + key, d, start);
    return EffectReload::Swapped;
}

bool HotReloader::shadowVariantsAffected(effect::Effect& live, const std::set<std::string>& changedPaths) const {
    if (changedPaths.empty()) return true;
    std::set<std::string> forward, shadow;
    for (describe::PassKind pass : describe::variantsOf(live.desc())) {
        if (describe::isBuiltOnDemand(pass)) continue;
        Diagnostics ignored;
        const effect::CompiledProgram* program = live.program(pass, {}, ignored);
        if (!program) continue;
        auto& into = describe::isDepthPass(pass) ? shadow : forward;
        for (const std::string& dependency : program->dependencies) into.insert(canonicalPath(dependency));
    }
    // Only a file that feeds the forward program and no shadow program (typically a fragment stage) leaves
    // the shadow maps as they are; the descriptor (state, defines) or anything unknown redraws them.
    for (const std::string& path : changedPaths)
        if (!forward.count(path) || shadow.count(path)) return true;
    return false;
}

bool HotReloader::reloadMaterial(const std::string& key) {
    const auto start = std::chrono::steady_clock::now();
    const Diagnostics d = mLibrary->reloadMaterial(key);
    record("material " + key, "material " + key, d, start);
    return !d.hasErrors();
}

bool HotReloader::rebuildWhole(const std::string& reason) {
    const auto start = std::chrono::steady_clock::now();
    auto library = std::make_unique<effect::Library>(mOptions.roots, mOptions.capabilities);
    library->setProgramCache(mOptions.programCache);
    auto renderer = Renderer::create(*library, mState, mOptions.scenePath, mLogger, {}, mOptions.camera);
    const std::string what = "scene " + mOptions.scenePath + " (" + reason + ")";
    if (!renderer) {
        record(what, "scene", renderer.diagnostics(), start);
        return false;
    }
    // The viewer keeps looking where it was: a reload is not a restart.
    if (mRenderer) (*renderer)->scene().setCamera(mRenderer->scene().desc().camera);
    mRenderer = renderer.take();  // the old renderer goes before the old library it points into
    mLibrary = std::move(library);
    // Everything was just rebuilt from the files as they are now.
    mProblems.clear();
    record(what, "scene", renderer.diagnostics(), start);
    ++mGeneration;
    ++mReloads;
    return true;
}

void HotReloader::report(const std::string& what, const Diagnostics& diagnostics) {
    if (diagnostics.hasErrors()) mProblems[what] = diagnostics;
    else mProblems.erase(what);
}

}  // namespace tessera::render
