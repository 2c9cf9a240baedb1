// The editing model (SceneEditing): every edit as an undo step over the live scene, with the file origins, autosave
// and saving that depend on the same history. Over 600 lines as one class on purpose: its parts share the history,
// the origins and the saved description, and splitting it into files would only spread the class (the text of a
// saved scene is built in scene_save.cpp; what a scene holds is asked of render::RenderScene).
#include "tessera/editor/scene_editing.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <limits>

#include "tessera/core/text.hpp"
#include "tessera/describe/document.hpp"

namespace tessera::editor {

namespace {

bool sameTransform(const describe::Transform& a, const describe::Transform& b) {
    return a.position == b.position && a.rotationDegrees == b.rotationDegrees && a.scale == b.scale;
}

// The file's objects and lights are the same ones (by name, in order): edits by index still mean them.
bool sameShape(const describe::SceneDesc& a, const describe::SceneDesc& b) {
    if (a.objects.size() != b.objects.size() || a.lights.size() != b.lights.size()) return false;
    for (std::size_t i = 0; i < a.objects.size(); ++i)
        if (a.objects[i].name != b.objects[i].name && !a.objects[i].name.empty()) return false;
    return true;
}

}  // namespace

std::string SceneEditing::labelOf(const std::string& name, const char* kind, std::size_t i) {
    return name.empty() ? kind + std::string(" ") + std::to_string(i) : name;
}

void SceneEditing::attach(render::Renderer* renderer, std::uint64_t generation, const asset::AssetRoots& roots) {
    if (renderer == mRenderer && generation == mGeneration) return;
    mRenderer = renderer;
    mGeneration = generation;
    if (!renderer) return;
    const describe::SceneDesc& live = renderer->scene().desc();
    // The file as it is now: what saving compares with (a model viewed directly has no scene file).
    describe::SceneDesc file;
    bool readable = !live.modelView.active;
    if (readable) {
        auto root = describe::loadDocument(roots.resolve(live.path), live.path);
        auto parsed = root ? describe::parseScene(*root) : Result<describe::SceneDesc>(root.diagnostics());
        readable = static_cast<bool>(parsed);
        if (parsed) file = parsed.take();
    }
    const bool keep = readable && live.path == mScenePath && sameShape(file, mSaved);
    if (keep && mHistory.dirty()) {
        // A reload re-read the files: the unsaved scene edits go back on top.
        reapply(file);
        say("unsaved scene edits kept over the reload", false);
    } else if (!keep) {
        if (mHistory.dirty()) {
            say("the scene's objects or lights changed in the file: " + std::to_string(mHistory.position()) + " unsaved scene edit(s) dropped", true);
        }
        mHistory.clear();
        mCamera = file.camera;
        mKind = Kind::None;
    }
    mScenePath = readable ? live.path : std::string();
    const bool newScene = readable && roots.resolve(live.path) != mSceneFile;
    mSceneFile = readable ? roots.resolve(live.path) : std::string();
    if (newScene && mAutosave.pending(mSceneFile)) {
        mAutosavePending = true;
        say("unsaved edits of this scene from an earlier session were kept: restore them in the outliner", false);
    }
    mMaterialsFolder = roots.resolve("data/materials");
    mRoots = roots;
    mSaved = std::move(file);
    const std::size_t fileLights = mSaved.lights.size();
    if (!keep || !mHistory.dirty())
        mOrigins = SceneOrigins::identity(live.objects.size(), fileLights, live.lights.size() - std::min(live.lights.size(), fileLights));
    if (!keep) mHistory.markSaved();
    remember();
    reapplyViewSettings();
}

void SceneEditing::reapply(const describe::SceneDesc& file) {
    render::Renderer& r = *mRenderer;
    // Structure first: file objects and lights removed in the editor go again, added ones come back at their places.
    std::vector<bool> keptObjects(file.objects.size(), false), keptLights(file.lights.size(), false);
    for (const int o : mOrigins.objects)
        if (o >= 0 && static_cast<std::size_t>(o) < keptObjects.size()) keptObjects[static_cast<std::size_t>(o)] = true;
    for (const int o : mOrigins.lights)
        if (o >= 0 && static_cast<std::size_t>(o) < keptLights.size()) keptLights[static_cast<std::size_t>(o)] = true;
    for (std::size_t i = file.objects.size(); i-- > 0;)
        if (!keptObjects[i]) r.scene().removeObject(i);
    for (std::size_t i = file.lights.size(); i-- > 0;)
        if (!keptLights[i]) r.scene().removeLight(i);
    for (std::size_t j = 0; j < mOrigins.objects.size() && j < mEdited.objects.size(); ++j)
        if (mOrigins.objects[j] == kNew) (void)r.scene().insertObject(j, mEdited.objects[j]);
    for (std::size_t j = 0; j < mOrigins.lights.size() && j < mEdited.lights.size(); ++j)
        if (mOrigins.lights[j] == kNew) r.scene().insertLight(j, mEdited.lights[j]);
    // Then the values, through the renderer's edit API (which keeps its shadow layout and render objects in step).
    const describe::SceneDesc& live = r.scene().desc();
    for (std::size_t i = 0; i < live.objects.size() && i < mEdited.objects.size(); ++i) {
        r.scene().setTransform(i, mEdited.objects[i].transform);
        r.scene().setObjectName(i, mEdited.objects[i].name);
        r.scene().setCastShadows(i, mEdited.objects[i].castShadows);
    }
    for (std::size_t i = 0; i < live.lights.size() && i < mEdited.lights.size() && i < mOrigins.lights.size(); ++i)
        if (mOrigins.lights[i] != kNotInFile) r.scene().setLight(i, mEdited.lights[i]);
    r.scene().setEnvironment(mEdited.environment, mEdited.ambient);
}

std::string SceneEditing::uniqueName(const std::string& base) const {
    auto taken = [&](const std::string& name) {
        for (const describe::Object& o : mRenderer->scene().desc().objects)
            if (o.name == name) return true;
        for (const describe::Light& l : mRenderer->scene().desc().lights)
            if (l.name == name) return true;
        return false;
    };
    if (!taken(base)) return base;
    for (int n = 2;; ++n)
        if (!taken(base + " " + std::to_string(n))) return base + " " + std::to_string(n);
}

SceneEditing::Placement SceneEditing::placeInView(const describe::Camera& view) {
    const glm::vec3 eye = view.position;
    const glm::vec3 toTarget = view.target - view.position;
    const float targetDistance = std::max(glm::length(toTarget), 1.0f);
    const glm::vec3 forward = glm::length(toTarget) > 1e-6f ? toTarget / glm::length(toTarget) : glm::vec3(0.0f, 0.0f, -1.0f);
    glm::vec3 ground;
    const float along = forward.y < -1e-3f ? -eye.y / forward.y : -1.0f;  // where the view's centre meets y = 0
    if (along > 0.0f && along < 20.0f * targetDistance) {
        ground = eye + forward * along;
    } else {
        ground = eye + forward * targetDistance;
        ground.y = 0.0f;
    }
    Placement p;
    p.scale = std::clamp(0.1f * glm::length(ground - eye), 0.05f, 20.0f);
    p.position = ground + glm::vec3(0.0f, 0.5f * p.scale, 0.0f);  // a unit primitive (half-height 0.5) standing on it
    return p;
}

bool SceneEditing::run(Command command) {
    if (!mRenderer) return false;
    const describe::SceneDesc& scene = mRenderer->scene().desc();
    switch (command) {
        case Command::Delete:
            if (mKind == Kind::Object && mIndex < scene.objects.size()) {
                removeObject(mIndex);
                return true;
            }
            if (mKind == Kind::Light && mIndex < mOrigins.lights.size() && mOrigins.lights[mIndex] != kNotInFile) {
                removeLight(mIndex);
                return true;
            }
            return false;
        case Command::Duplicate:
            if (mKind != Kind::Object || mIndex >= scene.objects.size()) return false;
            return !duplicateObject(mIndex).hasErrors();
        case Command::Rename:
            if (mKind != Kind::Object || mIndex >= scene.objects.size()) return false;
            mRenameRequested = true;
            return true;
    }
    return false;
}

describe::Object SceneEditing::newObject(describe::MeshKind kind, const glm::vec3& at, const std::string& material, const std::string& file) const {
    describe::Object o;
    o.mesh.kind = kind;
    o.material = material;
    o.transform.position = at;
    switch (kind) {
        case describe::MeshKind::Sphere: o.mesh.radius = 0.5f; break;
        case describe::MeshKind::Box: o.mesh.boxSize = glm::vec3(1.0f); break;
        case describe::MeshKind::Cylinder: o.mesh.radius = 0.4f, o.mesh.height = 1.0f; break;
        case describe::MeshKind::Model:
            o.mesh.model = file;
            o.model = describe::effectModelPlacement(file, {});
            break;
        case describe::MeshKind::PatchGrid: break;
    }
    const std::string stem = kind == describe::MeshKind::Model ? std::filesystem::path(file).stem().string() : std::string(enumName(kind));
    o.name = mRenderer ? uniqueName(stem) : stem;
    return o;
}

describe::Light SceneEditing::newLight(describe::LightType type, const glm::vec3& at) const {
    describe::Light l;
    l.type = type;
    l.position = at;
    l.power = type == describe::LightType::Directional ? 1.0f : 5.0f;
    l.range = 10.0f;
    l.attenuation = {1.0f, 0.0f, 0.1f};
    l.direction = {0.0f, -1.0f, 0.0f};
    l.name = mRenderer ? uniqueName(std::string(enumName(type)) + " light") : std::string(enumName(type)) + " light";
    return l;
}

Diagnostics SceneEditing::insertObject(std::size_t index, const describe::Object& object, int origin) {
    const std::size_t lights = mRenderer->scene().desc().lights.size();
    Diagnostics d = mRenderer->scene().insertObject(index, object);
    if (d.hasErrors()) return d;
    mOrigins.objects.insert(mOrigins.objects.begin() + static_cast<std::ptrdiff_t>(std::min(index, mOrigins.objects.size())), origin);
    mOrigins.lights.insert(mOrigins.lights.end(), mRenderer->scene().desc().lights.size() - lights, kNotInFile);  // a model's lights
    remember();
    reapplyViewSettings();
    return d;
}

void SceneEditing::setDebugViews(std::size_t object, unsigned views) {
    if (!mRenderer || object >= mRenderer->scene().desc().objects.size()) return;
    const std::string key = labelOf(mRenderer->scene().desc().objects[object].name, "object", object);
    if (Diagnostics d = mRenderer->scene().setDebugViews(object, views); d.hasErrors()) {
        say("cannot show the debug view of " + key + ":\n" + d.str(), true);
        return;
    }
    if (views) mDebugViews[key] = views;
    else mDebugViews.erase(key);
}

void SceneEditing::setHidden(std::size_t object, bool hidden) {
    if (!mRenderer || object >= mRenderer->scene().desc().objects.size()) return;
    mRenderer->scene().setHidden(object, hidden);
    const std::string key = labelOf(mRenderer->scene().desc().objects[object].name, "object", object);
    if (hidden) mHidden.insert(key);
    else mHidden.erase(key);
}

void SceneEditing::reapplyViewSettings() {
    if (!mRenderer || (mDebugViews.empty() && mHidden.empty())) return;
    const auto& objects = mRenderer->scene().desc().objects;
    for (std::size_t i = 0; i < objects.size(); ++i) {
        const std::string key = labelOf(objects[i].name, "object", i);
        if (const auto it = mDebugViews.find(key); it != mDebugViews.end() && mRenderer->scene().debugViews(i) != it->second)
            (void)mRenderer->scene().setDebugViews(i, it->second);
        if (mHidden.count(key)) mRenderer->scene().setHidden(i, true);
    }
}

std::pair<describe::Object, int> SceneEditing::takeObject(std::size_t index) {
    std::pair<describe::Object, int> taken{mRenderer->scene().desc().objects[index], index < mOrigins.objects.size() ? mOrigins.objects[index] : kNew};
    // The model's lights leave with it.
    std::vector<std::size_t> lights;
    for (const render::ModelInstance& m : mRenderer->scene().models())
        if (m.object == index)
            for (const auto& [light, l] : m.lights) lights.push_back(light);
    std::sort(lights.rbegin(), lights.rend());
    for (const std::size_t l : lights)
        if (l < mOrigins.lights.size()) mOrigins.lights.erase(mOrigins.lights.begin() + static_cast<std::ptrdiff_t>(l));
    mRenderer->scene().removeObject(index);
    if (index < mOrigins.objects.size()) mOrigins.objects.erase(mOrigins.objects.begin() + static_cast<std::ptrdiff_t>(index));
    if (mKind == Kind::Object && mIndex >= mRenderer->scene().desc().objects.size()) mKind = Kind::None;
    remember();
    return taken;
}

void SceneEditing::insertLight(std::size_t index, const describe::Light& light, int origin) {
    mRenderer->scene().insertLight(index, light);
    mOrigins.lights.insert(mOrigins.lights.begin() + static_cast<std::ptrdiff_t>(std::min(index, mOrigins.lights.size())), origin);
    remember();
}

std::pair<describe::Light, int> SceneEditing::takeLight(std::size_t index) {
    std::pair<describe::Light, int> taken{mRenderer->scene().desc().lights[index], index < mOrigins.lights.size() ? mOrigins.lights[index] : kNew};
    mRenderer->scene().removeLight(index);
    if (index < mOrigins.lights.size()) mOrigins.lights.erase(mOrigins.lights.begin() + static_cast<std::ptrdiff_t>(index));
    if (mKind == Kind::Light && mIndex >= mRenderer->scene().desc().lights.size()) mKind = Kind::None;
    remember();
    return taken;
}

Diagnostics SceneEditing::addObject(describe::Object object) {
    Diagnostics d;
    if (!mRenderer) return d;
    const std::size_t index = mRenderer->scene().desc().objects.size();
    d = insertObject(index, object, kNew);
    if (d.hasErrors()) {
        say("cannot add '" + object.name + "':\n" + d.str(), true);
        return d;
    }
    mHistory.record(
        "add " + object.name, [this, index] { (void)takeObject(index); },
        [this, index, object] { (void)insertObject(index, object, kNew); });
    selectObject(index);
    return d;
}

Diagnostics SceneEditing::duplicateObject(std::size_t object) {
    if (!mRenderer || object >= mRenderer->scene().desc().objects.size()) return {};
    describe::Object copy = mRenderer->scene().desc().objects[object];
    copy.name = uniqueName(copy.name);
    copy.transform.position.x += 1.0f;  // beside the original, not inside it
    return addObject(std::move(copy));
}

Diagnostics SceneEditing::addModel(const std::string& file, const glm::vec3& at) {
    Diagnostics d;
    if (!mRenderer || !mRoots) return d;
    if (!mRoots->contains(file)) {
        d.error({file}, mRoots->outside(file));
        say("cannot add " + file + ": " + d.str(), true);
        return d;
    }
    const std::string named = mRoots->display(mRoots->resolve(file));  // as the scene file will name it
    describe::Object o = newObject(describe::MeshKind::Model, at, mNewMaterial, named);
    if (named.ends_with(".gltf") || named.ends_with(".glb")) {  // a glTF scene: its own node tree and PBR materials
        o.model = describe::ModelPlacement{};
        o.model->file = named;
        o.material.clear();
    }
    return addObject(std::move(o));
}

std::string lowerExtension(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension;
}

int SceneEditing::dropFiles(const std::vector<std::string>& paths, const describe::Camera& view) {
    static const char* kModels[] = {".gltf", ".glb", ".obj", ".fbx", ".dae", ".ply", ".stl", ".3ds"};
    const glm::vec3 forward = glm::normalize(view.target - view.position);
    int added = 0;
    std::string ignored;
    for (std::size_t i = 0; i < paths.size(); ++i) {
        const std::string extension = lowerExtension(paths[i]);
        if (std::find(std::begin(kModels), std::end(kModels), extension) == std::end(kModels)) {
            ignored += (ignored.empty() ? "" : ", ") + std::filesystem::path(paths[i]).filename().string();
            continue;
        }
        // Several files side by side, in front of the view.
        const glm::vec3 at = view.position + forward * 4.0f + glm::vec3(1.5f * static_cast<float>(i), 0.0f, 0.0f);
        if (!addModel(paths[i], at).hasErrors()) ++added;
    }
    if (!ignored.empty()) {
        say("dropped files that are not models were left: " + ignored + " (textures are set in the material panel's files)", true);
    }
    return added;
}

void SceneEditing::removeObject(std::size_t object) {
    if (!mRenderer || object >= mRenderer->scene().desc().objects.size()) return;
    auto [taken, origin] = takeObject(object);
    mHistory.record(
        "delete " + taken.name, [this, object, taken = taken, origin = origin] { (void)insertObject(object, taken, origin); },
        [this, object] { (void)takeObject(object); });
}

void SceneEditing::addLight(describe::Light light) {
    if (!mRenderer) return;
    // Before the lights that models bring (they follow the scene file's, in load order).
    std::size_t index = 0;
    while (index < mOrigins.lights.size() && mOrigins.lights[index] != kNotInFile) ++index;
    insertLight(index, light, kNew);
    mHistory.record(
        "add " + light.name, [this, index] { (void)takeLight(index); }, [this, index, light] { insertLight(index, light, kNew); });
    selectLight(index);
}

void SceneEditing::removeLight(std::size_t light) {
    if (!mRenderer || light >= mRenderer->scene().desc().lights.size()) return;
    if (light < mOrigins.lights.size() && mOrigins.lights[light] == kNotInFile) {
        say("a model's light is removed with its model (or by 'lights: false' on the object)", true);
        return;
    }
    auto [taken, origin] = takeLight(light);
    mHistory.record(
        "delete " + taken.name, [this, light, taken = taken, origin = origin] { insertLight(light, taken, origin); },
        [this, light] { (void)takeLight(light); });
}

void SceneEditing::setName(std::size_t object, const std::string& name) {
    if (!mRenderer || object >= mRenderer->scene().desc().objects.size() || mRenderer->scene().desc().objects[object].name == name) return;
    auto apply = [this, object](const std::string& n) {
        if (!mRenderer || object >= mRenderer->scene().desc().objects.size()) return;
        mRenderer->scene().setObjectName(object, n);
        remember();
    };
    const std::string before = mRenderer->scene().desc().objects[object].name;
    apply(name);
    mHistory.change<std::string>("rename " + before, {}, before, name, apply);
}

Diagnostics SceneEditing::setMaterial(std::size_t object, const std::string& material) {
    if (!mRenderer || object >= mRenderer->scene().desc().objects.size()) return {};
    describe::Object before = mRenderer->scene().desc().objects[object];
    if (before.material == material || !before.hasMaterial()) return {};
    describe::Object after = before;
    after.material = material;
    return rebuildObject(object, before, after, "material of " + before.name, "cannot use " + material);
}

Diagnostics SceneEditing::setModelVariant(std::size_t object, const std::string& variant) {
    if (!mRenderer || object >= mRenderer->scene().desc().objects.size()) return {};
    describe::Object before = mRenderer->scene().desc().objects[object];
    if (!before.model || before.model->variant == variant) return {};
    describe::Object after = before;
    after.model->variant = variant;
    return rebuildObject(object, before, after, "variant of " + before.name, "cannot show variant '" + variant + "'");
}

Diagnostics SceneEditing::rebuildObject(std::size_t object, const describe::Object& before, const describe::Object& after, const std::string& step,
                                        const std::string& failure) {
    auto apply = [this, object](const describe::Object& o) {
        if (!mRenderer || object >= mRenderer->scene().desc().objects.size()) return Diagnostics{};
        const int origin = object < mOrigins.objects.size() ? mOrigins.objects[object] : kNew;
        const describe::Object old = takeObject(object).first;
        Diagnostics d = insertObject(object, o, origin);
        if (d.hasErrors()) (void)insertObject(object, old, origin);
        return d;
    };
    Diagnostics d = apply(after);
    if (d.hasErrors()) {
        say(failure + ":\n" + d.str(), true);
        return d;
    }
    mHistory.change<describe::Object>(step, {}, before, after, [apply](const describe::Object& o) { (void)apply(o); });
    selectObject(object);
    return d;
}

void SceneEditing::selectObject(std::size_t object) {
    mKind = Kind::Object;
    mIndex = object;
}

namespace {
void grow(std::optional<asset::Bounds>& into, const asset::Bounds& b) {
    if (!into) into = b;
    else into = asset::Bounds{glm::min(into->min, b.min), glm::max(into->max, b.max)};
}
}  // namespace

std::optional<asset::Bounds> SceneEditing::selectionBounds() const {
    if (!mRenderer) return std::nullopt;
    std::optional<asset::Bounds> out;
    if (mKind == Kind::Object) {
        for (const render::RenderObject& o : mRenderer->scene().objects())
            if (o.object == static_cast<int>(mIndex) && o.debugView < 0) grow(out, o.worldBounds);
    } else if (mKind == Kind::Light && mIndex < mRenderer->scene().desc().lights.size()) {
        const glm::vec3 at = mRenderer->scene().desc().lights[mIndex].position;
        out = asset::Bounds{at - glm::vec3(1.0f), at + glm::vec3(1.0f)};
    }
    return out;
}

std::optional<asset::Bounds> SceneEditing::sceneBounds() const {
    if (!mRenderer) return std::nullopt;
    std::optional<asset::Bounds> out;
    for (const render::RenderObject& o : mRenderer->scene().objects()) {
        const glm::vec3 size = o.worldBounds.max - o.worldBounds.min;
        if (o.debugView >= 0 || std::max({size.x, size.y, size.z}) > 1000.0f) continue;
        grow(out, o.worldBounds);
    }
    return out;
}

void SceneEditing::selectLight(std::size_t light) {
    mKind = Kind::Light;
    mIndex = light;
}

void SceneEditing::remember() {
    if (!mRenderer) return;
    mEdited.objects = mRenderer->scene().desc().objects;
    mEdited.lights = mRenderer->scene().desc().lights;
    mEdited.environment = mRenderer->scene().desc().environment;
    mEdited.ambient = mRenderer->scene().desc().ambient;
}

describe::SceneDesc SceneEditing::editedScene() const {
    describe::SceneDesc s = mSaved;
    s.objects = mRenderer->scene().desc().objects;
    s.lights = mRenderer->scene().desc().lights;
    s.environment = mRenderer->scene().desc().environment;
    s.ambient = mRenderer->scene().desc().ambient;
    s.camera = mCamera;
    return s;
}

void SceneEditing::setTransform(std::size_t object, const describe::Transform& to, bool merge) {
    if (!mRenderer || object >= mRenderer->scene().desc().objects.size()) return;
    const describe::Transform before = mRenderer->scene().desc().objects[object].transform;
    if (sameTransform(before, to)) return;
    auto apply = [this, object](const describe::Transform& t) {
        if (!mRenderer || object >= mRenderer->scene().desc().objects.size()) return;
        mRenderer->scene().setTransform(object, t);
        remember();
    };
    apply(to);
    const std::string name = labelOf(mRenderer->scene().desc().objects[object].name, "object", object);
    const char* verb = before.position != to.position ? "move " : before.rotationDegrees != to.rotationDegrees ? "rotate " : "scale ";
    mHistory.change<describe::Transform>(verb + name, merge ? "objects[" + std::to_string(object) + "].transform" : std::string(), before, to, apply);
}

void SceneEditing::setLight(std::size_t light, const describe::Light& to, bool merge) {
    if (!mRenderer || light >= mRenderer->scene().desc().lights.size()) return;
    const describe::Light before = mRenderer->scene().desc().lights[light];
    auto apply = [this, light](const describe::Light& l) {
        if (!mRenderer || light >= mRenderer->scene().desc().lights.size()) return;
        mRenderer->scene().setLight(light, l);  // lays the shadow maps out again when the change needs it
        remember();
    };
    apply(to);
    mHistory.change<describe::Light>("edit light " + labelOf(to.name, "light", light), merge ? "lights[" + std::to_string(light) + "]" : std::string(),
                                     before, to, apply);
}

void SceneEditing::setSceneCamera(const describe::Camera& to) {
    const describe::Camera before = mCamera;
    mCamera = to;
    mHistory.change<describe::Camera>("scene camera", "camera", before, to, [this](const describe::Camera& c) { mCamera = c; });
    mHistory.closeMerge();
}

void SceneEditing::setEnvironment(const describe::Environment& to, const glm::vec3& ambient) {
    if (!mRenderer) return;
    using Lighting = std::pair<describe::Environment, glm::vec3>;
    const Lighting before{mRenderer->scene().desc().environment, mRenderer->scene().desc().ambient};
    auto apply = [this](const Lighting& v) {
        if (!mRenderer) return;
        mRenderer->scene().setEnvironment(v.first, v.second);  // the renderer rebuilds the environment when its inputs change
        remember();
    };
    apply({to, ambient});
    mHistory.change<Lighting>("environment", "environment", before, {to, ambient}, apply);
}

bool SceneEditing::undo() { return step(false); }
bool SceneEditing::redo() { return step(true); }

bool SceneEditing::step(bool forward) {
    const std::string label = forward ? mHistory.redoLabel() : mHistory.undoLabel();
    if (!(forward ? mHistory.redo() : mHistory.undo())) return false;
    say((forward ? "redid " : "undid ") + label, false);
    return true;
}

void SceneEditing::say(std::string message, bool error) {
    mMessage = std::move(message);
    mMessageIsError = error;
    mMessageNew = true;
}

void SceneEditing::discardEdits() {
    mEditsDiscarded = true;
    if (!mSceneFile.empty() && mAutosave.enabled()) mAutosave.discard(mSceneFile);
    mAutosaveWritten = false;
}

void SceneEditing::autosave(double now) {
    if (!mRenderer || mSceneFile.empty() || !mAutosave.enabled() || mEditsDiscarded) return;
    if (!mHistory.dirty()) {
        if (mAutosaveWritten) mAutosave.discard(mSceneFile);  // saved, or undone back to the file
        mAutosaveWritten = false;
        return;
    }
    if (mHistory.revision() == mAutosavedRevision || now - mLastAutosave < 5.0) return;
    mLastAutosave = now;
    std::string why;
    const auto text = readRegularFile(mSceneFile, kMaxDescriptorBytes, why);
    if (!text) return;
    auto patched = patchScene(*text, mSceneFile, mSaved, editedScene(), mOrigins);
    if (patched && mAutosave.write(mSceneFile, *patched)) {
        mAutosavedRevision = mHistory.revision();
        mAutosaveWritten = true;
    }
}

Diagnostics SceneEditing::saveModelViewAs(const std::string& path, const describe::Camera& view, const std::vector<ModelOverride>& overrides) {
    Diagnostics d;
    if (!mRenderer) return d;
    const describe::SceneDesc& live = mRenderer->scene().desc();
    // The lights the model did not bring (the view's sun): the model's come back with it.
    std::vector<std::size_t> sceneLights;
    for (std::size_t i = 0; i < live.lights.size(); ++i)
        if (!mRenderer->scene().modelLight(i)) sceneLights.push_back(i);
    const std::string file = mRoots ? mRoots->resolve(path) : path;
    if (std::filesystem::exists(file)) {
        d.error({path}, "exists already: the model's scene is saved into a new file only");
    } else if (auto text = modelViewSceneText(live, view, sceneLights, overrides, path); !text) {
        d = text.diagnostics();
    } else if (!writeFileAtomically(file, *text)) {
        d.error({path}, "cannot be written");
    }
    say(d.hasErrors() ? d.str() : "saved the model with " + std::to_string(overrides.size()) + " material override(s) as " + path + ": open it to go on with them",
        d.hasErrors());
    return d;
}

Diagnostics SceneEditing::save() {
    Diagnostics d;
    if (!mRenderer || mScenePath.empty()) {
        d.error({}, "there is no scene file to save into (a model viewed directly, or the scene did not load)");
    } else {
        const describe::SceneDesc current = editedScene();
        d = saveScene(mSceneFile, mSaved, current, mOrigins);
        if (!d.hasErrors()) {
            // The file now lists the objects in their order, and the lights that are not a model's.
            mSaved.objects = current.objects;
            mSaved.lights.clear();
            SceneOrigins saved;
            for (std::size_t i = 0; i < current.objects.size(); ++i) saved.objects.push_back(static_cast<int>(i));
            for (std::size_t j = 0; j < current.lights.size(); ++j) {
                const bool model = j < mOrigins.lights.size() && mOrigins.lights[j] == kNotInFile;
                saved.lights.push_back(model ? kNotInFile : static_cast<int>(mSaved.lights.size()));
                if (!model) mSaved.lights.push_back(current.lights[j]);
            }
            mOrigins = std::move(saved);
            mSaved.camera = mCamera;
            mSaved.environment = current.environment;
            mSaved.ambient = current.ambient;
            mHistory.markSaved();
            mAutosave.discard(mSceneFile);
            mAutosaveWritten = false;
            mAutosavePending = false;
        }
    }
    say(d.hasErrors() ? d.str() : "saved the scene into " + mScenePath, d.hasErrors());
    return d;
}

std::optional<std::pair<std::string, bool>> SceneEditing::takeMessage() {
    if (!mMessageNew) return std::nullopt;
    mMessageNew = false;
    return std::make_pair(mMessage, mMessageIsError);
}

}  // namespace tessera::editor
