#pragma once
// The game's windows, composed from engine/ui's generated inspectors: view and timings, camera, the outliner
// (lights and objects, undo, save) and post settings on the left; the selected material (parameters, textures, save) on the right; hot reload
// problems at the bottom whenever something is broken.
#include <string>

#include "camera_controller.hpp"
#include "tessera/render/hot_reload.hpp"
#include "tessera/ui/frame_stats.hpp"
#include "tessera/ui/material_edits.hpp"
#include "tessera/ui/scene_editor.hpp"

namespace tessera::game {

struct ViewSettings {
    bool wireframe = false;
    bool vsync = true;
    bool timing = true;  // GPU timer queries per pass (TimingMode::Queries)
};

class Panels {
public:
    Panels(ui::MaterialEdits& edits, ui::SceneEditor& sceneEditor) : mEdits(edits), mSceneEditor(sceneEditor) {}
    // The material the inspector shows (a library key); the scene's first one when it is not in the scene.
    void select(std::string materialKey) { mSelected = std::move(materialKey); }
    // `camera` is null until the scene first loaded.
    void draw(render::HotReloader& reloader, CameraController* camera, const ui::FrameStats& stats, ViewSettings& view, int width, int height);

private:
    void sceneWindow(render::Renderer& renderer, effect::Library& library, CameraController& camera, const ui::FrameStats& stats,
                     ViewSettings& view, int height);
    void postSection(render::Renderer& renderer, effect::Library& library);
    void outlinerWindow(render::Renderer& renderer, int height);
    void materialWindow(render::HotReloader& reloader, render::Renderer& renderer, effect::Library& library, int width, int height);
    void materialActions(const std::string& key, effect::Library& library);
    void reloadWindow(const render::HotReloader& reloader, int width, int height);

    ui::MaterialEdits& mEdits;
    ui::SceneEditor& mSceneEditor;
    std::string mSelected;  // library key of the material shown on the right
    int mFollowed = -1;
    float mSideWidth = 370.0f;  // this frame's side panel width     // the outliner's selected object the material panel last followed
    std::string mMessage;   // result of the last save
    bool mMessageIsError = false;
};

}  // namespace tessera::game
