// The scene editor's widgets: the outliner tree, the add menu, the selection's inspector, and what it draws
// over the view (the selection's outline and the translate gizmo). The edits themselves are scene_editor.cpp's.
#include <imgui.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <limits>

#include "tessera/ui/light_editor.hpp"
#include "tessera/ui/material_edits.hpp"
#include "tessera/ui/parameter_inspector.hpp"
#include "tessera/ui/scene_editor.hpp"

namespace tessera::ui {

void SceneEditor::draw(const describe::Camera& view) {
    if (!mRenderer) return;
    const describe::SceneDesc& scene = mRenderer->scene().desc();
    ImGui::BeginDisabled(!mHistory.canUndo());
    if (ImGui::Button("Undo")) undo();
    ImGui::EndDisabled();
    sameLineIfFits("Redo");
    ImGui::BeginDisabled(!mHistory.canRedo());
    if (ImGui::Button("Redo")) redo();
    ImGui::EndDisabled();
    sameLineIfFits("Save scene");
    ImGui::BeginDisabled(!mHistory.dirty() || mScenePath.empty());
    if (ImGui::Button("Save scene")) (void)save();
    ImGui::EndDisabled();
    if (scene.modelView.active) {
        // A model on its own has no scene file: this writes one that places it with the material edits as overrides.
        sameLineIfFits("Save as scene");
        if (ImGui::Button("Save as scene")) (void)saveModelViewAs(suggestModelScenePath(), view, mModelOverrides ? mModelOverrides() : std::vector<editor::ModelOverride>{});
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("writes %s: the model with its material edits as overrides, kept when the model is exported again",
                                                      suggestModelScenePath().c_str());
    }
    sameLineIfFits("unsaved edits");
    ImGui::TextDisabled(mScenePath.empty() ? "(no scene file)" : mHistory.dirty() ? "unsaved edits" : "saved");
    if (mHistory.canUndo()) ImGui::TextDisabled("Ctrl+Z: %s", mHistory.undoLabel().c_str());
    if (mAutosavePending) {
        ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.35f, 1.0f), "Unsaved edits from an earlier session were kept.");
        if (ImGui::Button("Restore them")) {
            // Written over the scene file (its text kept beside the side file); the hot reload loads it.
            const bool ok = mAutosave.restore(mSceneFile);
            say(ok ? "restored the autosaved edits into " + mScenePath : "cannot restore the autosave of " + mScenePath, !ok);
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
        if (ImGui::Selectable("environment", mKind == Kind::Environment)) mKind = Kind::Environment;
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
                const std::string label = labelOf(o.name, "object", i) + (o.model ? "  (" + o.model->file + ")" : "") +
                                          (mRenderer->scene().hidden(i) ? "  (hidden)" : "");
                const bool selected = mKind == Kind::Object && mIndex == i;
                const render::ModelInstance* model = nullptr;
                for (const render::ModelInstance& m : mRenderer->scene().models())
                    if (m.object == i && m.data && !m.data->nodes.empty()) model = &m;
                if (model) {
                    // A glTF model's node tree under its object (read only: the model file places its nodes).
                    const ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_SpanAvailWidth | (selected ? ImGuiTreeNodeFlags_Selected : 0);
                    const bool open = ImGui::TreeNodeEx("model", flags, "%s", label.c_str());
                    if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) selectObject(i);
                    if (open) {
                        drawModelNodes(*model->data);
                        ImGui::TreePop();
                    }
                } else if (ImGui::Selectable(label.c_str(), selected)) {
                    selectObject(i);
                }
                ImGui::PopID();
            }
            ImGui::TreePop();
        }
    }
    ImGui::EndChild();
    drawAddMenu(view);
    ImGui::Separator();
    if (mKind == Kind::Object || mKind == Kind::Light) drawGizmoChoice();
    drawInspector(view);
    // A drag ends when its widget lets go: the next change is a new undo step.
    if (!ImGui::IsAnyItemActive() && !mGizmo.dragging()) mHistory.closeMerge();
}

std::string SceneEditor::suggestModelScenePath() const {
    if (!mRenderer || mRenderer->scene().desc().objects.empty()) return "data/scenes/model.scene.yaml";
    const std::string stem = std::filesystem::path(mRenderer->scene().desc().path).stem().string();
    for (int n = 1;; ++n) {
        const std::string path = "data/scenes/" + stem + (n > 1 ? "_" + std::to_string(n) : std::string()) + ".scene.yaml";
        if (!std::filesystem::exists(mRoots ? mRoots->resolve(path) : path)) return path;
    }
}

void SceneEditor::drawModelNodes(const asset::ModelData& model) {
    std::vector<std::vector<int>> children(model.nodes.size());
    std::vector<int> roots;
    for (std::size_t n = 0; n < model.nodes.size(); ++n) {
        const int parent = model.nodes[n].parent;
        (parent >= 0 && static_cast<std::size_t>(parent) < model.nodes.size() ? children[static_cast<std::size_t>(parent)] : roots).push_back(static_cast<int>(n));
    }
    std::function<void(int)> node = [&](int n) {
        const asset::ModelNode& m = model.nodes[static_cast<std::size_t>(n)];
        const std::string name = (m.name.empty() ? "node " + std::to_string(n) : m.name) +
                                 (m.meshes.empty() ? std::string() : "  (" + std::to_string(m.meshes.size()) + (m.meshes.size() == 1 ? " mesh)" : " meshes)"));
        ImGui::PushID(n);
        const auto& below = children[static_cast<std::size_t>(n)];
        if (ImGui::TreeNodeEx("node", below.empty() ? ImGuiTreeNodeFlags_Leaf | ImGuiTreeNodeFlags_NoTreePushOnOpen : 0, "%s", name.c_str()) && !below.empty()) {
            for (const int c : below) node(c);
            ImGui::TreePop();
        }
        ImGui::PopID();
    };
    for (const int r : roots) node(r);
}

void SceneEditor::drawOverlay(const glm::mat4& viewProjection, int width, int height) const {
    if (!mRenderer || mKind == Kind::None || mKind == Kind::Camera) return;
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const ImU32 colour = IM_COL32(255, 200, 60, 230);
    const GizmoView view{viewProjection, {static_cast<float>(width), static_cast<float>(height)}};
    auto line = [&](const glm::vec3& a, const glm::vec3& b) {
        const auto pa = toScreen(view, a), pb = toScreen(view, b);
        if (pa && pb) draw->AddLine(ImVec2(pa->x, pa->y), ImVec2(pb->x, pb->y), colour, 1.5f);
    };
    if (mKind == Kind::Object) {
        if (mIndex >= mRenderer->scene().desc().objects.size()) return;
        asset::Bounds box{glm::vec3(std::numeric_limits<float>::max()), glm::vec3(-std::numeric_limits<float>::max())};
        bool any = false;
        for (const render::RenderObject& r : mRenderer->scene().objects())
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
    if (mIndex >= mRenderer->scene().desc().lights.size()) return;
    const describe::Light& l = mRenderer->scene().desc().lights[mIndex];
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
    if (const auto at = toScreen(view, l.position)) draw->AddCircleFilled(ImVec2(at->x, at->y), 4.0f, colour);
}

namespace {

// A light's axes for the gizmo: it shines along -z (as a camera looks).
glm::mat3 lightAxes(const glm::vec3& direction) {
    const glm::vec3 z = -glm::normalize(direction);
    const glm::vec3 up = std::abs(z.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 x = glm::normalize(glm::cross(up, z));
    return glm::mat3(x, glm::cross(z, x), z);
}

}  // namespace

void SceneEditor::manipulate(const glm::mat4& viewProjection, int width, int height) {
    drawOverlay(viewProjection, width, height);
    if (!mRenderer) return;
    const ImGuiIO& io = ImGui::GetIO();
    const GizmoView view{viewProjection, {static_cast<float>(width), static_cast<float>(height)}};
    GizmoSnap snap;
    if (io.KeyCtrl) snap = {0.25f, 15.0f, 0.1f};
    if (mKind == Kind::Object && mIndex < mRenderer->scene().desc().objects.size()) {
        describe::Transform t = mRenderer->scene().desc().objects[mIndex].transform;
        GizmoTarget target = GizmoTarget::of(t);
        if (mGizmo.manipulate(view, mGizmoMode, mGizmoSpace, target, snap)) {
            target.applyTo(t);
            setTransform(mIndex, t);
        }
    } else if (mKind == Kind::Light && mIndex < mRenderer->scene().desc().lights.size() &&
               mRenderer->scene().desc().lights[mIndex].type != describe::LightType::Directional) {
        // Lights move and turn (a spot light's cone); they have no scale.
        describe::Light l = mRenderer->scene().desc().lights[mIndex];
        const GizmoMode mode = mGizmoMode == GizmoMode::Scale || (l.type == describe::LightType::Point && mGizmoMode == GizmoMode::Rotate)
                                   ? GizmoMode::Translate : mGizmoMode;
        GizmoTarget target{l.position, lightAxes(l.direction), glm::vec3(1.0f)};
        if (mGizmo.manipulate(view, mode, mGizmoSpace, target, snap)) {
            l.position = target.position;
            l.direction = -glm::normalize(target.rotation[2]);
            setLight(mIndex, l);
        }
    }
    if (!mGizmo.dragging() && !ImGui::IsAnyItemActive()) mHistory.closeMerge();
}

void SceneEditor::drawGizmoChoice() {
    int mode = static_cast<int>(mGizmoMode);
    ImGui::TextUnformatted("gizmo");
    ImGui::SameLine();
    ImGui::RadioButton("move (1)", &mode, 0);
    const float circle = ImGui::GetFrameHeight();
    sameLineIfFits("rotate (2)", circle);
    ImGui::RadioButton("rotate (2)", &mode, 1);
    sameLineIfFits("scale (3)", circle);
    ImGui::RadioButton("scale (3)", &mode, 2);
    mGizmoMode = static_cast<GizmoMode>(mode);
    bool local = mGizmoSpace == GizmoSpace::Local;
    if (ImGui::Checkbox("local axes (4)", &local)) mGizmoSpace = local ? GizmoSpace::Local : GizmoSpace::World;
    sameLineIfFits("Ctrl: snap");
    ImGui::TextDisabled("Ctrl: snap");
}

void SceneEditor::drawAddMenu(const describe::Camera& view) {
    // New things go where the player looks: on the ground under the view's centre, sized to the distance.
    const Placement place = placeInView(view);
    const glm::vec3 at = place.position;
    const auto sized = [&](describe::Object o) {
        o.transform.scale = glm::vec3(place.scale);
        return o;
    };
    if (ImGui::Button("+ object")) ImGui::OpenPopup("add object");
    ImGui::SameLine();
    if (ImGui::Button("+ light")) ImGui::OpenPopup("add light");
    if (ImGui::BeginPopup("add object")) {
        for (const describe::MeshKind kind : {describe::MeshKind::Sphere, describe::MeshKind::Box, describe::MeshKind::Cylinder})
            if (ImGui::Selectable(std::string(enumName(kind)).c_str())) (void)addObject(sized(newObject(kind, at, mNewMaterial)));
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
            if (ImGui::Selectable(std::string(enumName(type)).c_str())) addLight(newLight(type, at + glm::vec3(0.0f, 2.0f * place.scale + 1.0f, 0.0f)));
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
    const describe::SceneDesc& scene = mRenderer->scene().desc();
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
        case Kind::Environment: {
            describe::Environment e = scene.environment;
            glm::vec3 ambient = scene.ambient;
            bool changed = ImGui::ColorEdit3("ambient", &ambient.x, ImGuiColorEditFlags_Float);
            if (!e.present) {
                ImGui::TextDisabled("no environment: only the ambient colour lights from everywhere");
            } else {
                static constexpr const char* kSources[] = {"uniform", "sky", "image"};
                ImGui::TextDisabled("%s%s", kSources[static_cast<int>(e.source) % 3], e.source == describe::EnvironmentSource::Image ? (" " + e.image).c_str() : "");
                changed = ImGui::ColorEdit3(e.source == describe::EnvironmentSource::Uniform ? "radiance" : "tint", &e.color.x, ImGuiColorEditFlags_Float) || changed;
                changed = ImGui::DragFloat("intensity", &e.intensity, 0.01f, 0.0f, 1e5f, "%.3f") || changed;
                if (e.source != describe::EnvironmentSource::Uniform)
                    changed = ImGui::SliderFloat("rotation", &e.rotationDegrees, -180.0f, 180.0f, "%.0f deg") || changed;
                if (e.source == describe::EnvironmentSource::Sky) changed = ImGui::SliderFloat("turbidity", &e.sky.turbidity, 1.7f, 10.0f, "%.2f") || changed;
                // Height fog: density per metre at its height, falling by e every `falloff` metres (0: uniform).
                changed = ImGui::DragFloat("fog density", &e.fog.density, 0.00002f, 0.0f, 10.0f, "%.5f /m") || changed;
                if (e.fog.density > 0.0f) {
                    changed = ImGui::DragFloat("fog height", &e.fog.height, 0.5f, -1e5f, 1e5f, "%.1f m") || changed;
                    changed = ImGui::DragFloat("fog falloff", &e.fog.falloff, 1.0f, 0.0f, 1e5f, "%.0f m") || changed;
                    changed = ImGui::ColorEdit3("fog colour", &e.fog.color.x, ImGuiColorEditFlags_Float) || changed;
                }
            }
            if (changed) setEnvironment(e, ambient);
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
            if (editLight(l, convertedDepthBias(*mRenderer, mIndex))) setLight(mIndex, l);  // the renderer lays shadows out again when needed
            break;
        }
        case Kind::Object: {
            if (mIndex >= scene.objects.size()) break;
            const describe::Object& o = scene.objects[mIndex];
            char name[128] = {};
            o.name.copy(name, sizeof name - 1);
            if (takeRenameRequest()) ImGui::SetKeyboardFocusHere();  // F2
            ImGui::InputText("name", name, sizeof name);
            if (ImGui::IsItemDeactivatedAfterEdit()) setName(mIndex, name);
            ImGui::TextDisabled("%s", o.model ? ("model " + o.model->file).c_str() : std::string(enumName(o.mesh.kind)).c_str());
            if (o.model) {
                // KHR_materials_variants: the file's material variants, chosen here and saved as `model: {variant}`.
                const std::vector<std::string>* variants = nullptr;
                for (const render::ModelInstance& m : mRenderer->scene().models())
                    if (m.object == mIndex && m.data && !m.data->variants.empty()) variants = &m.data->variants;
                if (variants && ImGui::BeginCombo("variant", o.model->variant.empty() ? "(default materials)" : o.model->variant.c_str())) {
                    std::string chosen = o.model->variant;
                    bool picked = false;
                    if (ImGui::Selectable("(default materials)", chosen.empty())) chosen.clear(), picked = true;
                    for (const std::string& v : *variants)
                        if (ImGui::Selectable(v.c_str(), v == chosen)) chosen = v, picked = true;
                    ImGui::EndCombo();
                    if (picked && chosen != o.model->variant) {
                        (void)setModelVariant(mIndex, chosen);  // errors are said as messages
                        break;                                  // the object was built again
                    }
                }
            }
            if (o.hasMaterial()) {
                // Every material file under data/materials, as a list to pick from.
                if (ImGui::BeginCombo("material", shortMaterialName(o.material).c_str())) {
                    if (ImGui::IsWindowAppearing()) {  // the folder is read when the list opens, not every frame
                        std::error_code ec;
                        const std::filesystem::path root = mMaterialsFolder;
                        mMaterialFiles.clear();
                        for (auto it = std::filesystem::recursive_directory_iterator(root, ec); !ec && it != std::filesystem::recursive_directory_iterator();
                             it.increment(ec))
                            if (it->path().string().ends_with(".material.yaml") && !it->path().parent_path().string().ends_with("debug"))
                                mMaterialFiles.push_back("data/materials/" + std::filesystem::relative(it->path(), root, ec).generic_string());
                        std::sort(mMaterialFiles.begin(), mMaterialFiles.end());
                    }
                    for (const std::string& f : mMaterialFiles)
                        if (ImGui::Selectable(shortMaterialName(f).c_str(), f == o.material)) {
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
            // Shown without "-0.0 deg" (a decomposed or typed rotation's negative zeros and float noise round to it).
            glm::vec3 shown = t.rotationDegrees;
            for (int k = 0; k < 3; ++k)
                if (std::abs(shown[k]) < 0.05f) shown[k] = 0.0f;
            if (ImGui::DragFloat3("rotation", &shown.x, 0.5f, -360.0f, 360.0f, "%.1f deg")) {
                t.rotationDegrees = shown;
                changed = true;
            }
            changed = ImGui::DragFloat3("scale", &t.scale.x, 0.01f, 1e-3f, 1e3f) || changed;
            if (changed) setTransform(mIndex, t);
            bool casts = current.castShadows;
            if (ImGui::Checkbox("casts shadows", &casts)) {
                const std::size_t i = mIndex;
                auto apply = [this, i](const bool& v) {
                    if (!mRenderer || i >= mRenderer->scene().desc().objects.size()) return;
                    mRenderer->scene().setCastShadows(i, v);
                    remember();
                };
                apply(casts);
                mHistory.change<bool>("shadows of " + labelOf(current.name, "object", i), {}, !casts, casts, apply);
            }
            // Hidden and debug views: view settings, not edits (no undo step, not saved).
            bool visible = !mRenderer->scene().hidden(mIndex);
            if (ImGui::Checkbox("visible", &visible)) setHidden(mIndex, !visible);
            ImGui::SameLine();
            unsigned views = mRenderer->scene().debugViews(mIndex);
            bool wire = views & render::debugViewBit(render::DebugView::Wireframe);
            bool normals = views & render::debugViewBit(render::DebugView::Normals);
            const bool a = ImGui::Checkbox("wireframe", &wire);
            ImGui::SameLine();
            const bool b = ImGui::Checkbox("normals", &normals);
            if (a || b)
                setDebugViews(mIndex, (wire ? render::debugViewBit(render::DebugView::Wireframe) : 0u) |
                                          (normals ? render::debugViewBit(render::DebugView::Normals) : 0u));
            break;
        }
    }
}

}  // namespace tessera::ui
