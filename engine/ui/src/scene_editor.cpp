#include "tessera/ui/scene_editor.hpp"

#include <imgui.h>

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
        for (std::size_t i = 0; i < live.objects.size() && i < mEdited.objects.size(); ++i) {
            live.objects[i].transform = mEdited.objects[i].transform;
            live.objects[i].name = mEdited.objects[i].name;
            live.objects[i].castShadows = mEdited.objects[i].castShadows;
            renderer->transformChanged(i);
        }
        for (std::size_t i = 0; i < file.lights.size() && i < mEdited.lights.size() && i < live.lights.size(); ++i) live.lights[i] = mEdited.lights[i];
        renderer->shadows().configure(live, renderer->shadows().viewportLayerSupported());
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
    mSceneFile = readable ? roots.resolve(live.path) : std::string();
    mSaved = std::move(file);
    mFileLights = mSaved.lights.size();
    mOrigins = editor::SceneOrigins::identity(live.objects.size(), mFileLights, live.lights.size() - std::min(live.lights.size(), mFileLights));
    if (!keep) mHistory.markSaved();
    remember();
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

Diagnostics SceneEditor::save() {
    Diagnostics d;
    if (!mRenderer || mScenePath.empty()) {
        d.error({}, "there is no scene file to save into (a model viewed directly, or the scene did not load)");
    } else {
        const describe::SceneDesc current = editedScene();
        d = editor::saveScene(mSceneFile, mSaved, current, mOrigins);
        if (!d.hasErrors()) {
            mSaved.objects = current.objects;
            mSaved.lights.assign(current.lights.begin(), current.lights.begin() + static_cast<std::ptrdiff_t>(std::min(mFileLights, current.lights.size())));
            mSaved.camera = mCamera;
            mHistory.markSaved();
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

    const float listHeight = std::max(120.0f, ImGui::GetContentRegionAvail().y * 0.45f);
    if (ImGui::BeginChild("outliner", ImVec2(0, listHeight), true)) {
        if (ImGui::Selectable("camera", mKind == Kind::Camera)) mKind = Kind::Camera;
        ImGui::SetNextItemOpen(true, ImGuiCond_FirstUseEver);
        if (ImGui::TreeNode("lights", "lights (%zu)", scene.lights.size())) {
            for (std::size_t i = 0; i < scene.lights.size(); ++i) {
                ImGui::PushID(static_cast<int>(i));
                const std::string label = labelOf(scene.lights[i].name, "light", i) + (i >= mFileLights ? "  (from a model)" : "");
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
    drawInspector(view);
    // A drag ends when its widget lets go: the next change is a new undo step.
    if (!ImGui::IsAnyItemActive()) mHistory.closeMerge();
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
            if (mIndex >= mFileLights) ImGui::TextDisabled("a model's light: edits are live only (the model file places it)");
            describe::Light l = scene.lights[mIndex];
            char name[128] = {};
            l.name.copy(name, sizeof name - 1);
            if (ImGui::InputText("name", name, sizeof name, ImGuiInputTextFlags_EnterReturnsTrue) || ImGui::IsItemDeactivatedAfterEdit()) {
                if (l.name != name) {
                    l.name = name;
                    setLight(mIndex, l, false);
                }
            }
            const auto [changed, layout] = editLight(l, convertedDepthBias(*mRenderer, mIndex));
            (void)layout;  // setLight re-lays the shadow maps out when needed
            if (changed) setLight(mIndex, l);
            break;
        }
        case Kind::Object: {
            if (mIndex >= scene.objects.size()) break;
            const describe::Object& o = scene.objects[mIndex];
            ImGui::TextDisabled("%s", o.model ? ("model " + o.model->file).c_str() : (std::string(enumName(o.mesh.kind)) + "  " + o.material).c_str());
            describe::Transform t = o.transform;
            bool changed = ImGui::DragFloat3("position", &t.position.x, 0.02f);
            changed = ImGui::DragFloat3("rotation", &t.rotationDegrees.x, 0.5f, -360.0f, 360.0f, "%.1f deg") || changed;
            changed = ImGui::DragFloat3("scale", &t.scale.x, 0.01f, 1e-3f, 1e3f) || changed;
            if (changed) setTransform(mIndex, t);
            bool casts = o.castShadows;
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
                mHistory.change<bool>("shadows of " + labelOf(o.name, "object", i), {}, !casts, casts, apply);
            }
            break;
        }
    }
}

}  // namespace tessera::ui
