#pragma once
// The scene editor's panels: an outliner of the camera, lights and objects, the selected item's inspector, the
// add menu, and over the view the selection's overlay and gizmo. What they change goes through the editing model
// (editor/scene_editing.hpp: undo steps, reload reconciliation, autosave, saving), which this draws.
#include <functional>
#include <string>
#include <vector>

#include "tessera/editor/scene_editing.hpp"
#include "tessera/ui/gizmo.hpp"

namespace tessera::ui {

using editor::lowerExtension;

class SceneEditor : public editor::SceneEditing {
public:
    // The outliner and inspector (inside a window the caller began). `view`: the camera the player looks
    // through, which "use this view" records as the scene's camera.
    void draw(const describe::Camera& view);
    // Over the view (ImGui's background list): the selected object's world box, a selected light's position,
    // a point light's range (three circles) or a spot light's cone. `viewProjection` of the frame drawn.
    void drawOverlay(const glm::mat4& viewProjection, int width, int height) const;
    // drawOverlay and the gizmo on the selection (an object, a point or spot light): move, rotate (objects and
    // spot lights) or scale (objects) along the world's or the selection's own axes (Ctrl: in steps of
    // 0.25 m, 15 degrees, 0.1x), one undo step per drag. The game's keys 1/2/3 pick the mode, 4 the axes.
    void manipulate(const glm::mat4& viewProjection, int width, int height);
    void setGizmo(GizmoMode mode, GizmoSpace space) { mGizmoMode = mode, mGizmoSpace = space; }
    // Where the material edits of a model viewed on its own come from when "Save as scene" writes them as overrides
    // (the app's MaterialEdits::modelOverrides of that model).
    void setModelOverrides(std::function<std::vector<editor::ModelOverride>()> overrides) { mModelOverrides = std::move(overrides); }
    // The scene file "Save as scene" proposes for a model viewed on its own: data/scenes/<model's name>.scene.yaml, or
    // _2, _3, ... where that exists.
    [[nodiscard]] std::string suggestModelScenePath() const;
    [[nodiscard]] GizmoMode gizmoMode() const { return mGizmoMode; }
    [[nodiscard]] GizmoSpace gizmoSpace() const { return mGizmoSpace; }
    // The cursor is on a gizmo arrow (or dragging one): a click there is not a pick.
    [[nodiscard]] bool gizmoHasMouse() const { return mGizmo.hovered() || mGizmo.dragging(); }

private:
    void drawInspector(const describe::Camera& view);
    void drawAddMenu(const describe::Camera& view);
    void drawGizmoChoice();
    void drawModelNodes(const asset::ModelData& model);  // a glTF model's node tree, in the outliner

    std::vector<std::string> mMaterialFiles;  // read when the material list opens
    std::function<std::vector<editor::ModelOverride>()> mModelOverrides;
    char mModelPath[256] = "data/models/pastry.obj";
    Gizmo mGizmo;
    GizmoMode mGizmoMode = GizmoMode::Translate;
    GizmoSpace mGizmoSpace = GizmoSpace::World;
};

}  // namespace tessera::ui
