#include "tessera/ui/scene_editor.hpp"

#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <limits>

#include "tessera/core/text.hpp"
#include "tessera/describe/document.hpp"
#include "tessera/ui/light_editor.hpp"

namespace tessera::ui {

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

std::string labelOf(const std::string& name, const char* kind, std::size_t i) { return name.empty() ? kind + std::string(" ") + std::to_string(i) : name; }

}  // namespace

void SceneEditor::attach(render::Renderer* renderer, std::uint64_t generation, const asset::AssetRoots& roots) {
    if (renderer == mRenderer && generation == mGeneration) return;
    mRenderer = renderer;
    mGeneration = generation;
    if (!renderer) return;
    describe::SceneDesc& live = renderer->scene();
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
        mMessage = "unsaved scene edits kept over the reload";
        mMessageIsError = false;
        mMessageNew = true;
    } else if (!keep) {
        if (mHistory.dirty()) {
            mMessage = "the scene's objects or lights changed in the file: " + std::to_string(mHistory.position()) + " unsaved scene edit(s) dropped";
            mMessageIsError = true;
            mMessageNew = true;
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
        mMessage = "unsaved edits of this scene from an earlier session were kept: restore them in the outliner";
        mMessageIsError = false;
        mMessageNew = true;
    }
    mMaterialsFolder = roots.resolve("data/materials");
    mRoots = roots;
    mSaved = std::move(file);
    mFileLights = mSaved.lights.size();
    if (!keep || !mHistory.dirty())
        mOrigins = editor::SceneOrigins::identity(live.objects.size(), mFileLights, live.lights.size() - std::min(live.lights.size(), mFileLights));
    if (!keep) mHistory.markSaved();
    remember();
}

void SceneEditor::reapply(const describe::SceneDesc& file) {
    render::Renderer& r = *mRenderer;
    // Structure first: file objects and lights removed in the editor go again, added ones come back at their places.
    std::vector<bool> keptObjects(file.objects.size(), false), keptLights(file.lights.size(), false);
    for (const int o : mOrigins.objects)
        if (o >= 0 && static_cast<std::size_t>(o) < keptObjects.size()) keptObjects[static_cast<std::size_t>(o)] = true;
    for (const int o : mOrigins.lights)
        if (o >= 0 && static_cast<std::size_t>(o) < keptLights.size()) keptLights[static_cast<std::size_t>(o)] = true;
    for (std::size_t i = file.objects.size(); i-- > 0;)
        if (!keptObjects[i]) r.removeObject(i);
    for (std::size_t i = file.lights.size(); i-- > 0;)
        if (!keptLights[i]) r.removeLight(i);
    for (std::size_t j = 0; j < mOrigins.objects.size() && j < mEdited.objects.size(); ++j)
        if (mOrigins.objects[j] == editor::kNew) (void)r.insertObject(j, mEdited.objects[j]);
    for (std::size_t j = 0; j < mOrigins.lights.size() && j < mEdited.lights.size(); ++j)
        if (mOrigins.lights[j] == editor::kNew) r.insertLight(j, mEdited.lights[j]);
    // Then the values.
    describe::SceneDesc& live = r.scene();
    for (std::size_t i = 0; i < live.objects.size() && i < mEdited.objects.size(); ++i) {
        live.objects[i].transform = mEdited.objects[i].transform;
        live.objects[i].name = mEdited.objects[i].name;
        live.objects[i].castShadows = mEdited.objects[i].castShadows;
        r.transformChanged(i);
    }
    for (std::size_t i = 0; i < live.lights.size() && i < mEdited.lights.size() && i < mOrigins.lights.size(); ++i)
        if (mOrigins.lights[i] != editor::kNotInFile) live.lights[i] = mEdited.lights[i];
    r.shadows().configure(live, r.shadows().viewportLayerSupported());
}

std::string SceneEditor::uniqueName(const std::string& base) const {
    auto taken = [&](const std::string& name) {
        for (const describe::Object& o : mRenderer->scene().objects)
            if (o.name == name) return true;
        for (const describe::Light& l : mRenderer->scene().lights)
            if (l.name == name) return true;
        return false;
    };
    if (!taken(base)) return base;
    for (int n = 2;; ++n)
        if (!taken(base + " " + std::to_string(n))) return base + " " + std::to_string(n);
}

describe::Object SceneEditor::newObject(describe::MeshKind kind, const glm::vec3& at, const std::string& material, const std::string& file) const {
    describe::Object o;
    o.mesh.kind = kind;
    o.material = material;
    o.transform.position = at;
    switch (kind) {
        case describe::MeshKind::Sphere: o.mesh.radius = 0.5f; break;
        case describe::MeshKind::Box: o.mesh.boxSize = glm::vec3(1.0f); break;
        case describe::MeshKind::Cylinder: o.mesh.radius = 0.4f, o.mesh.height = 1.0f; break;
        case describe::MeshKind::Model: o.mesh.model = file; break;
        case describe::MeshKind::PatchGrid: break;
    }
    const std::string stem = kind == describe::MeshKind::Model ? std::filesystem::path(file).stem().string() : std::string(enumName(kind));
    o.name = mRenderer ? uniqueName(stem) : stem;
    return o;
}

describe::Light SceneEditor::newLight(describe::LightType type, const glm::vec3& at) const {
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

Diagnostics SceneEditor::insertObject(std::size_t index, const describe::Object& object, int origin) {
    const std::size_t lights = mRenderer->scene().lights.size();
    Diagnostics d = mRenderer->insertObject(index, object);
    if (d.hasErrors()) return d;
    mOrigins.objects.insert(mOrigins.objects.begin() + static_cast<std::ptrdiff_t>(std::min(index, mOrigins.objects.size())), origin);
    mOrigins.lights.insert(mOrigins.lights.end(), mRenderer->scene().lights.size() - lights, editor::kNotInFile);  // a model's lights
    remember();
    return d;
}

std::pair<describe::Object, int> SceneEditor::takeObject(std::size_t index) {
    std::pair<describe::Object, int> taken{mRenderer->scene().objects[index], index < mOrigins.objects.size() ? mOrigins.objects[index] : editor::kNew};
    // The model's lights leave with it.
    std::vector<std::size_t> lights;
    for (const render::ModelInstance& m : mRenderer->models())
        if (m.object == index)
            for (const auto& [light, l] : m.lights) lights.push_back(light);
    std::sort(lights.rbegin(), lights.rend());
    for (const std::size_t l : lights)
        if (l < mOrigins.lights.size()) mOrigins.lights.erase(mOrigins.lights.begin() + static_cast<std::ptrdiff_t>(l));
    mRenderer->removeObject(index);
    if (index < mOrigins.objects.size()) mOrigins.objects.erase(mOrigins.objects.begin() + static_cast<std::ptrdiff_t>(index));
    if (mKind == Kind::Object && mIndex >= mRenderer->scene().objects.size()) mKind = Kind::None;
    remember();
    return taken;
}

void SceneEditor::insertLight(std::size_t index, const describe::Light& light, int origin) {
    mRenderer->insertLight(index, light);
    mOrigins.lights.insert(mOrigins.lights.begin() + static_cast<std::ptrdiff_t>(std::min(index, mOrigins.lights.size())), origin);
    remember();
}

std::pair<describe::Light, int> SceneEditor::takeLight(std::size_t index) {
    std::pair<describe::Light, int> taken{mRenderer->scene().lights[index], index < mOrigins.lights.size() ? mOrigins.lights[index] : editor::kNew};
    mRenderer->removeLight(index);
    if (index < mOrigins.lights.size()) mOrigins.lights.erase(mOrigins.lights.begin() + static_cast<std::ptrdiff_t>(index));
    if (mKind == Kind::Light && mIndex >= mRenderer->scene().lights.size()) mKind = Kind::None;
    remember();
    return taken;
}

Diagnostics SceneEditor::addObject(describe::Object object) {
    Diagnostics d;
    if (!mRenderer) return d;
    const std::size_t index = mRenderer->scene().objects.size();
    d = insertObject(index, object, editor::kNew);
    if (d.hasErrors()) {
        mMessage = "cannot add '" + object.name + "':\n" + d.str();
        mMessageIsError = true;
        mMessageNew = true;
        return d;
    }
    mHistory.record(
        "add " + object.name, [this, index] { (void)takeObject(index); },
        [this, index, object] { (void)insertObject(index, object, editor::kNew); });
    selectObject(index);
    return d;
}

Diagnostics SceneEditor::duplicateObject(std::size_t object) {
    if (!mRenderer || object >= mRenderer->scene().objects.size()) return {};
    describe::Object copy = mRenderer->scene().objects[object];
    copy.name = uniqueName(copy.name);
    copy.transform.position.x += 1.0f;  // beside the original, not inside it
    return addObject(std::move(copy));
}

Diagnostics SceneEditor::addModel(const std::string& file, const glm::vec3& at) {
    Diagnostics d;
    if (!mRenderer || !mRoots) return d;
    if (!mRoots->contains(file)) {
        d.error({file}, mRoots->outside(file));
        mMessage = "cannot add " + file + ": " + d.str();
        mMessageIsError = true;
        mMessageNew = true;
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

int SceneEditor::dropFiles(const std::vector<std::string>& paths, const describe::Camera& view) {
    static const char* kModels[] = {".gltf", ".glb", ".obj", ".fbx", ".dae", ".ply", ".stl", ".3ds"};
    const glm::vec3 forward = glm::normalize(view.target - view.position);
    int added = 0;
    std::string ignored;
    for (std::size_t i = 0; i < paths.size(); ++i) {
        std::string extension = std::filesystem::path(paths[i]).extension().string();
        std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (std::find(std::begin(kModels), std::end(kModels), extension) == std::end(kModels)) {
            ignored += (ignored.empty() ? "" : ", ") + std::filesystem::path(paths[i]).filename().string();
            continue;
        }
        // Several files side by side, in front of the view.
        const glm::vec3 at = view.position + forward * 4.0f + glm::vec3(1.5f * static_cast<float>(i), 0.0f, 0.0f);
        if (!addModel(paths[i], at).hasErrors()) ++added;
    }
    if (!ignored.empty()) {
        mMessage = "dropped files that are not models were left: " + ignored + " (textures are set in the material panel's files)";
        mMessageIsError = true;
        mMessageNew = true;
    }
    return added;
}

void SceneEditor::removeObject(std::size_t object) {
    if (!mRenderer || object >= mRenderer->scene().objects.size()) return;
    auto [taken, origin] = takeObject(object);
    mHistory.record(
        "delete " + taken.name, [this, object, taken = taken, origin = origin] { (void)insertObject(object, taken, origin); },
        [this, object] { (void)takeObject(object); });
}

void SceneEditor::addLight(describe::Light light) {
    if (!mRenderer) return;
    // Before the lights that models bring (they follow the scene file's, in load order).
    std::size_t index = 0;
    while (index < mOrigins.lights.size() && mOrigins.lights[index] != editor::kNotInFile) ++index;
    insertLight(index, light, editor::kNew);
    mHistory.record(
        "add " + light.name, [this, index] { (void)takeLight(index); }, [this, index, light] { insertLight(index, light, editor::kNew); });
    selectLight(index);
}

void SceneEditor::removeLight(std::size_t light) {
    if (!mRenderer || light >= mRenderer->scene().lights.size()) return;
    if (light < mOrigins.lights.size() && mOrigins.lights[light] == editor::kNotInFile) {
        mMessage = "a model's light is removed with its model (or by 'lights: false' on the object)";
        mMessageIsError = true;
        mMessageNew = true;
        return;
    }
    auto [taken, origin] = takeLight(light);
    mHistory.record(
        "delete " + taken.name, [this, light, taken = taken, origin = origin] { insertLight(light, taken, origin); },
        [this, light] { (void)takeLight(light); });
}

void SceneEditor::setName(std::size_t object, const std::string& name) {
    if (!mRenderer || object >= mRenderer->scene().objects.size() || mRenderer->scene().objects[object].name == name) return;
    auto apply = [this, object](const std::string& n) {
        if (!mRenderer || object >= mRenderer->scene().objects.size()) return;
        mRenderer->scene().objects[object].name = n;
        remember();
    };
    const std::string before = mRenderer->scene().objects[object].name;
    apply(name);
    mHistory.change<std::string>("rename " + before, {}, before, name, apply);
}

Diagnostics SceneEditor::setMaterial(std::size_t object, const std::string& material) {
    if (!mRenderer || object >= mRenderer->scene().objects.size()) return {};
    describe::Object before = mRenderer->scene().objects[object];
    if (before.material == material || before.model) return {};
    describe::Object after = before;
    after.material = material;
    auto apply = [this, object](const describe::Object& o) {
        if (!mRenderer || object >= mRenderer->scene().objects.size()) return Diagnostics{};
        const int origin = object < mOrigins.objects.size() ? mOrigins.objects[object] : editor::kNew;
        const describe::Object old = takeObject(object).first;
        Diagnostics d = insertObject(object, o, origin);
        if (d.hasErrors()) (void)insertObject(object, old, origin);
        return d;
    };
    Diagnostics d = apply(after);
    if (d.hasErrors()) {
        mMessage = "cannot use " + material + ":\n" + d.str();
        mMessageIsError = true;
        mMessageNew = true;
        return d;
    }
    mHistory.change<describe::Object>("material of " + before.name, {}, before, after, [apply](const describe::Object& o) { (void)apply(o); });
    selectObject(object);
    return d;
}

void SceneEditor::selectObject(std::size_t object) {
    mKind = Kind::Object;
    mIndex = object;
}

void SceneEditor::selectLight(std::size_t light) {
    mKind = Kind::Light;
    mIndex = light;
}

void SceneEditor::remember() {
    if (!mRenderer) return;
    mEdited.objects = mRenderer->scene().objects;
    mEdited.lights = mRenderer->scene().lights;
}

describe::SceneDesc SceneEditor::editedScene() const {
    describe::SceneDesc s = mSaved;
    s.objects = mRenderer->scene().objects;
    s.lights = mRenderer->scene().lights;
    s.camera = mCamera;
    return s;
}

void SceneEditor::setTransform(std::size_t object, const describe::Transform& to, bool merge) {
    if (!mRenderer || object >= mRenderer->scene().objects.size()) return;
    const describe::Transform before = mRenderer->scene().objects[object].transform;
    if (sameTransform(before, to)) return;
    auto apply = [this, object](const describe::Transform& t) {
        if (!mRenderer || object >= mRenderer->scene().objects.size()) return;
        mRenderer->scene().objects[object].transform = t;
        mRenderer->transformChanged(object);
        remember();
    };
    apply(to);
    const std::string name = labelOf(mRenderer->scene().objects[object].name, "object", object);
    mHistory.change<describe::Transform>("move " + name, merge ? "objects[" + std::to_string(object) + "].transform" : std::string(), before, to, apply);
}

void SceneEditor::setLight(std::size_t light, const describe::Light& to, bool merge) {
    if (!mRenderer || light >= mRenderer->scene().lights.size()) return;
    const describe::Light before = mRenderer->scene().lights[light];
    auto apply = [this, light](const describe::Light& l) {
        if (!mRenderer || light >= mRenderer->scene().lights.size()) return;
        describe::Light& now = mRenderer->scene().lights[light];
        // A new type, shadow on or off, or a cone past 90 degrees moves the light to other shadow maps.
        const bool layout = now.type != l.type || now.shadow.enabled != l.shadow.enabled || now.shadow.size != l.shadow.size ||
                            (now.outerAngleDegrees > 90.0f) != (l.outerAngleDegrees > 90.0f);
        now = l;
        if (layout) mRenderer->shadows().configure(mRenderer->scene(), mRenderer->shadows().viewportLayerSupported());
        remember();
    };
    apply(to);
    mHistory.change<describe::Light>("edit light " + labelOf(to.name, "light", light), merge ? "lights[" + std::to_string(light) + "]" : std::string(),
                                     before, to, apply);
}

void SceneEditor::setSceneCamera(const describe::Camera& to) {
    const describe::Camera before = mCamera;
    mCamera = to;
    mHistory.change<describe::Camera>("scene camera", "camera", before, to, [this](const describe::Camera& c) { mCamera = c; });
    mHistory.closeMerge();
}

bool SceneEditor::undo() {
    const std::string label = mHistory.undoLabel();
    if (!mHistory.undo()) return false;
    mMessage = "undid " + label;
    mMessageIsError = false;
    mMessageNew = true;
    return true;
}

bool SceneEditor::redo() {
    const std::string label = mHistory.redoLabel();
    if (!mHistory.redo()) return false;
    mMessage = "redid " + label;
    mMessageIsError = false;
    mMessageNew = true;
    return true;
}

void SceneEditor::autosave(double now) {
    if (!mRenderer || mSceneFile.empty() || !mAutosave.enabled()) return;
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
    auto patched = editor::patchScene(*text, mSceneFile, mSaved, editedScene(), mOrigins);
    if (patched && mAutosave.write(mSceneFile, *patched)) {
        mAutosavedRevision = mHistory.revision();
        mAutosaveWritten = true;
    }
}

Diagnostics SceneEditor::save() {
    Diagnostics d;
    if (!mRenderer || mScenePath.empty()) {
        d.error({}, "there is no scene file to save into (a model viewed directly, or the scene did not load)");
    } else {
        const describe::SceneDesc current = editedScene();
        d = editor::saveScene(mSceneFile, mSaved, current, mOrigins);
        if (!d.hasErrors()) {
            // The file now lists the objects in their order, and the lights that are not a model's.
            mSaved.objects = current.objects;
            mSaved.lights.clear();
            editor::SceneOrigins saved;
            for (std::size_t i = 0; i < current.objects.size(); ++i) saved.objects.push_back(static_cast<int>(i));
            for (std::size_t j = 0; j < current.lights.size(); ++j) {
                const bool model = j < mOrigins.lights.size() && mOrigins.lights[j] == editor::kNotInFile;
                saved.lights.push_back(model ? editor::kNotInFile : static_cast<int>(mSaved.lights.size()));
                if (!model) mSaved.lights.push_back(current.lights[j]);
            }
            mOrigins = std::move(saved);
            mFileLights = mSaved.lights.size();
            mSaved.camera = mCamera;
            mHistory.markSaved();
            mAutosave.discard(mSceneFile);
            mAutosaveWritten = false;
            mAutosavePending = false;
        }
    }
    mMessage = d.hasErrors() ? d.str() : "saved the scene into " + mScenePath;
    mMessageIsError = d.hasErrors();
    mMessageNew = true;
    return d;
}

std::optional<std::pair<std::string, bool>> SceneEditor::takeMessage() {
    if (!mMessageNew) return std::nullopt;
    mMessageNew = false;
    return std::make_pair(mMessage, mMessageIsError);
}

void SceneEditor::draw(const describe::Camera& view) {
    if (!mRenderer) return;
    describe::SceneDesc& scene = mRenderer->scene();
    ImGui::BeginDisabled(!mHistory.canUndo());
    if (ImGui::Button("Undo")) undo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!mHistory.canRedo());
    if (ImGui::Button("Redo")) redo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!mHistory.dirty() || mScenePath.empty());
    if (ImGui::Button("Save scene")) (void)save();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled(mScenePath.empty() ? "(no scene file)" : mHistory.dirty() ? "unsaved edits" : "saved");
    if (mHistory.canUndo()) ImGui::TextDisabled("Ctrl+Z: %s", mHistory.undoLabel().c_str());
    if (mAutosavePending) {
        ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.35f, 1.0f), "Unsaved edits from an earlier session were kept.");
        if (ImGui::Button("Restore them")) {
            // Written over the scene file (its text kept beside the side file); the hot reload loads it.
            const bool ok = mAutosave.restore(mSceneFile);
            mMessage = ok ? "restored the autosaved edits into " + mScenePath : "cannot restore the autosave of " + mScenePath;
            mMessageIsError = !ok;
            mMessageNew = true;
            mAutosavePending = false;
        }
        ImGui::SameLine();
        if (ImGui::Button("Discard them")) {
            mAutosave.discard(mSceneFile);
            mAutosavePending = false;
        }
    }

    const float listHeight = std::max(120.0f, ImGui::GetContentRegionAvail().y * 0.45f);
    if (ImGui::BeginChild("outliner", ImVec2(0, listHeight), true)) {
        if (ImGui::Selectable("camera", mKind == Kind::Camera)) mKind = Kind::Camera;
        ImGui::SetNextItemOpen(true, ImGuiCond_FirstUseEver);
        if (ImGui::TreeNode("lights", "lights (%zu)", scene.lights.size())) {
            for (std::size_t i = 0; i < scene.lights.size(); ++i) {
                ImGui::PushID(static_cast<int>(i));
                const bool model = i < mOrigins.lights.size() && mOrigins.lights[i] == editor::kNotInFile;
                const std::string label = labelOf(scene.lights[i].name, "light", i) + (model ? "  (from a model)" : "");
                if (ImGui::Selectable(label.c_str(), mKind == Kind::Light && mIndex == i)) {
                    mKind = Kind::Light;
                    mIndex = i;
                }
                ImGui::PopID();
            }
            ImGui::TreePop();
        }
        ImGui::SetNextItemOpen(true, ImGuiCond_FirstUseEver);
        if (ImGui::TreeNode("objects", "objects (%zu)", scene.objects.size())) {
            for (std::size_t i = 0; i < scene.objects.size(); ++i) {
                ImGui::PushID(static_cast<int>(i));
                const describe::Object& o = scene.objects[i];
                const std::string label = labelOf(o.name, "object", i) + (o.model ? "  (" + o.model->file + ")" : "");
                if (ImGui::Selectable(label.c_str(), mKind == Kind::Object && mIndex == i)) {
                    mKind = Kind::Object;
                    mIndex = i;
                }
                ImGui::PopID();
            }
            ImGui::TreePop();
        }
    }
    ImGui::EndChild();
    drawAddMenu(view);
    ImGui::Separator();
    drawInspector(view);
    // A drag ends when its widget lets go: the next change is a new undo step.
    if (!ImGui::IsAnyItemActive() && !mGizmo.dragging()) mHistory.closeMerge();
}

void SceneEditor::drawOverlay(const glm::mat4& viewProjection, int width, int height) const {
    if (!mRenderer || mKind == Kind::None || mKind == Kind::Camera) return;
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const ImU32 colour = IM_COL32(255, 200, 60, 230);
    // A world point on the screen; false behind the camera.
    auto project = [&](const glm::vec3& p, ImVec2& out) {
        const glm::vec4 c = viewProjection * glm::vec4(p, 1.0f);
        if (c.w <= 1e-4f) return false;
        out = ImVec2((c.x / c.w * 0.5f + 0.5f) * static_cast<float>(width), (0.5f - c.y / c.w * 0.5f) * static_cast<float>(height));
        return true;
    };
    auto line = [&](const glm::vec3& a, const glm::vec3& b) {
        ImVec2 pa, pb;
        if (project(a, pa) && project(b, pb)) draw->AddLine(pa, pb, colour, 1.5f);
    };
    if (mKind == Kind::Object) {
        if (mIndex >= mRenderer->scene().objects.size()) return;
        asset::Bounds box{glm::vec3(std::numeric_limits<float>::max()), glm::vec3(-std::numeric_limits<float>::max())};
        bool any = false;
        for (const render::RenderObject& r : mRenderer->objects())
            if (r.object == static_cast<int>(mIndex)) {
                box.min = glm::min(box.min, r.worldBounds.min);
                box.max = glm::max(box.max, r.worldBounds.max);
                any = true;
            }
        if (!any) return;
        for (int e = 0; e < 12; ++e) {  // the box's 12 edges: 4 along each axis
            const int axis = e / 4, a = (axis + 1) % 3, b = (axis + 2) % 3;
            glm::vec3 p = box.min, q;
            p[a] = (e & 1) ? box.max[a] : box.min[a];
            p[b] = (e & 2) ? box.max[b] : box.min[b];
            q = p;
            q[axis] = box.max[axis];
            line(p, q);
        }
        return;
    }
    if (mIndex >= mRenderer->scene().lights.size()) return;
    const describe::Light& l = mRenderer->scene().lights[mIndex];
    constexpr int kSteps = 48;
    auto circle = [&](const glm::vec3& centre, const glm::vec3& u, const glm::vec3& v, float radius) {
        for (int i = 0; i < kSteps; ++i) {
            const float a0 = 6.2831853f * static_cast<float>(i) / kSteps, a1 = 6.2831853f * static_cast<float>(i + 1) / kSteps;
            line(centre + radius * (std::cos(a0) * u + std::sin(a0) * v), centre + radius * (std::cos(a1) * u + std::sin(a1) * v));
        }
    };
    if (l.type == describe::LightType::Point) {
        circle(l.position, {1, 0, 0}, {0, 1, 0}, l.range);
        circle(l.position, {1, 0, 0}, {0, 0, 1}, l.range);
        circle(l.position, {0, 1, 0}, {0, 0, 1}, l.range);
    } else {
        const glm::vec3 d = glm::normalize(l.direction);
        const glm::vec3 u = glm::normalize(glm::cross(d, std::abs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
        const glm::vec3 v = glm::cross(d, u);
        if (l.type == describe::LightType::Spot) {
            // The outer cone to the light's range: its rim and four lines from the apex.
            const float half = glm::radians(std::min(l.outerAngleDegrees, 170.0f) * 0.5f);
            const float rim = l.range * std::tan(half);
            const glm::vec3 end = l.position + d * l.range * std::cos(std::min(half, 1.2f));
            circle(end, u, v, std::min(rim, l.range));
            for (const glm::vec3& side : {u, -u, v, -v}) line(l.position, end + side * std::min(rim, l.range));
        } else {
            line(l.position, l.position + d * 3.0f);  // a directional light: where it shines
        }
    }
    ImVec2 at;
    if (project(l.position, at)) draw->AddCircleFilled(at, 4.0f, colour);
}

void SceneEditor::manipulate(const glm::mat4& viewProjection, int width, int height) {
    drawOverlay(viewProjection, width, height);
    if (!mRenderer) return;
    const GizmoView view{viewProjection, {static_cast<float>(width), static_cast<float>(height)}};
    const float snap = ImGui::GetIO().KeyCtrl ? 0.25f : 0.0f;
    if (mKind == Kind::Object && mIndex < mRenderer->scene().objects.size()) {
        describe::Transform t = mRenderer->scene().objects[mIndex].transform;
        if (mGizmo.manipulate(view, t.position, snap)) setTransform(mIndex, t);
    } else if (mKind == Kind::Light && mIndex < mRenderer->scene().lights.size() &&
               mRenderer->scene().lights[mIndex].type != describe::LightType::Directional) {
        describe::Light l = mRenderer->scene().lights[mIndex];
        if (mGizmo.manipulate(view, l.position, snap)) setLight(mIndex, l);
    }
    if (!mGizmo.dragging() && !ImGui::IsAnyItemActive()) mHistory.closeMerge();
}

void SceneEditor::drawAddMenu(const describe::Camera& view) {
    // New things go where the player looks: a few metres in front of the view.
    const glm::vec3 forward = glm::normalize(view.target - view.position);
    const glm::vec3 at = view.position + forward * 4.0f;
    if (ImGui::Button("+ object")) ImGui::OpenPopup("add object");
    ImGui::SameLine();
    if (ImGui::Button("+ light")) ImGui::OpenPopup("add light");
    if (ImGui::BeginPopup("add object")) {
        for (const describe::MeshKind kind : {describe::MeshKind::Sphere, describe::MeshKind::Box, describe::MeshKind::Cylinder})
            if (ImGui::Selectable(std::string(enumName(kind)).c_str())) (void)addObject(newObject(kind, at, mNewMaterial));
        ImGui::Separator();
        ImGui::SetNextItemWidth(220.0f);
        ImGui::InputText("##model", mModelPath, sizeof mModelPath);
        ImGui::SameLine();
        if (ImGui::Button("add model")) {
            (void)addModel(mModelPath, at);
            ImGui::CloseCurrentPopup();
        }
        ImGui::TextDisabled("new primitives use %s", mNewMaterial.c_str());
        ImGui::EndPopup();
    }
    if (ImGui::BeginPopup("add light")) {
        for (const describe::LightType type : {describe::LightType::Point, describe::LightType::Spot, describe::LightType::Directional})
            if (ImGui::Selectable(std::string(enumName(type)).c_str())) addLight(newLight(type, at + glm::vec3(0.0f, 2.0f, 0.0f)));
        ImGui::EndPopup();
    }
    if (mKind == Kind::Object || (mKind == Kind::Light && mIndex < mOrigins.lights.size() && mOrigins.lights[mIndex] != editor::kNotInFile)) {
        ImGui::SameLine();
        if (mKind == Kind::Object && ImGui::Button("duplicate")) (void)duplicateObject(mIndex);
        ImGui::SameLine();
        if (ImGui::Button("delete")) {
            if (mKind == Kind::Object) removeObject(mIndex);
            else removeLight(mIndex);
        }
    }
}

void SceneEditor::drawInspector(const describe::Camera& view) {
    describe::SceneDesc& scene = mRenderer->scene();
    switch (mKind) {
        case Kind::None: ImGui::TextDisabled("select a light or an object above"); break;
        case Kind::Camera: {
            describe::Camera c = mCamera;
            ImGui::TextDisabled("the camera the scene file starts with");
            bool changed = ImGui::DragFloat3("position", &c.position.x, 0.05f);
            changed = ImGui::DragFloat3("target", &c.target.x, 0.05f) || changed;
            changed = ImGui::SliderFloat("fov", &c.fovDegrees, 10.0f, 120.0f, "%.0f deg") || changed;
            if (changed) {
                const describe::Camera before = mCamera;
                mCamera = c;
                mHistory.change<describe::Camera>("scene camera", "camera", before, c, [this](const describe::Camera& v) { mCamera = v; });
            }
            if (ImGui::Button("use this view")) {
                describe::Camera v = mCamera;
                v.position = view.position;
                v.target = view.target;
                v.fovDegrees = view.fovDegrees;
                setSceneCamera(v);
            }
            break;
        }
        case Kind::Light: {
            if (mIndex >= scene.lights.size()) break;
            if (mIndex < mOrigins.lights.size() && mOrigins.lights[mIndex] == editor::kNotInFile)
                ImGui::TextDisabled("a model's light: edits are live only (the model file places it)");
            describe::Light l = scene.lights[mIndex];
            char name[128] = {};
            l.name.copy(name, sizeof name - 1);
            ImGui::InputText("name", name, sizeof name);
            if (ImGui::IsItemDeactivatedAfterEdit() && l.name != name) {
                l.name = name;
                setLight(mIndex, l, false);
            }
            const auto [changed, layout] = editLight(l, convertedDepthBias(*mRenderer, mIndex));
            (void)layout;  // setLight re-lays the shadow maps out when needed
            if (changed) setLight(mIndex, l);
            break;
        }
        case Kind::Object: {
            if (mIndex >= scene.objects.size()) break;
            const describe::Object& o = scene.objects[mIndex];
            char name[128] = {};
            o.name.copy(name, sizeof name - 1);
            ImGui::InputText("name", name, sizeof name);
            if (ImGui::IsItemDeactivatedAfterEdit()) setName(mIndex, name);
            ImGui::TextDisabled("%s", o.model ? ("model " + o.model->file).c_str() : std::string(enumName(o.mesh.kind)).c_str());
            if (!o.model) {
                // Every material file under data/materials, as a list to pick from.
                if (ImGui::BeginCombo("material", o.material.c_str())) {
                    std::error_code ec;
                    const std::filesystem::path root = mMaterialsFolder;
                    std::vector<std::string> files;
                    for (auto it = std::filesystem::recursive_directory_iterator(root, ec); !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
                        if (it->path().string().ends_with(".material.yaml"))
                            files.push_back("data/materials/" + std::filesystem::relative(it->path(), root, ec).generic_string());
                    std::sort(files.begin(), files.end());
                    for (const std::string& f : files)
                        if (ImGui::Selectable(f.c_str(), f == o.material)) {
                            const std::size_t i = mIndex;
                            mNewMaterial = f;
                            (void)setMaterial(i, f);
                        }
                    ImGui::EndCombo();
                }
                if (mIndex >= scene.objects.size()) break;
            }
            const describe::Object& current = scene.objects[mIndex];  // setMaterial rebuilt the list
            describe::Transform t = current.transform;
            bool changed = ImGui::DragFloat3("position", &t.position.x, 0.02f);
            changed = ImGui::DragFloat3("rotation", &t.rotationDegrees.x, 0.5f, -360.0f, 360.0f, "%.1f deg") || changed;
            changed = ImGui::DragFloat3("scale", &t.scale.x, 0.01f, 1e-3f, 1e3f) || changed;
            if (changed) setTransform(mIndex, t);
            bool casts = current.castShadows;
            if (ImGui::Checkbox("casts shadows", &casts)) {
                const std::size_t i = mIndex;
                auto apply = [this, i](const bool& v) {
                    if (!mRenderer || i >= mRenderer->scene().objects.size()) return;
                    mRenderer->scene().objects[i].castShadows = v;
                    for (render::RenderObject& r : mRenderer->objects())
                        if (r.object == static_cast<int>(i)) r.castShadows = v;
                    remember();
                };
                apply(casts);
                mHistory.change<bool>("shadows of " + labelOf(current.name, "object", i), {}, !casts, casts, apply);
            }
            break;
        }
    }
}

}  // namespace tessera::ui
