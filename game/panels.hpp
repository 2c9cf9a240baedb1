#pragma once
// The game's windows, composed from engine/ui's generated inspectors: view and timings, camera, the outliner
// (lights and objects, undo, save) and post settings on the left; the selected material (parameters, textures, save) on the right; hot reload
// problems at the bottom whenever something is broken.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tessera/editor/view_camera.hpp"
#include "tessera/render/hot_reload.hpp"
#include "tessera/ui/frame_stats.hpp"
#include "tessera/ui/material_edits.hpp"
#include "tessera/ui/scene_editor.hpp"
#include "tessera/ui/timeline.hpp"

namespace tessera::game {

struct ViewSettings {
    ui::Playback playback;  // the scene clock (the timeline panel)
    bool wireframe = false;
    bool vsync = true;
    bool timing = true;  // GPU timer queries per pass (TimingMode::Queries)
    std::string quality = "high";  // the pipeline's quality preset in use
};

class Panels {
public:
    Panels(ui::MaterialEdits& edits, ui::SceneEditor& sceneEditor) : mEdits(edits), mSceneEditor(sceneEditor) {}
    // The material the inspector shows (a library key); the scene's first one when it is not in the scene.
    void select(std::string materialKey) { mSelected = std::move(materialKey); }
    // The texture slot (material key, parameter) under the mouse in the last frame: where a dropped image goes.
    [[nodiscard]] const std::pair<std::string, std::string>& textureSlot() const { return mTextureSlot; }
    // The pipeline's switches and post values that differ from its file, written into it (the quit prompt's
    // "save all" too).
    [[nodiscard]] Diagnostics savePipeline(render::Renderer& renderer, effect::Library& library);
    // `camera` is null until the scene first loaded.
    // The last save's, revert's or "save as"'s outcome, once (the app shows it as a toast).
    [[nodiscard]] std::optional<std::pair<std::string, bool>> takeMessage();
    void draw(render::HotReloader& reloader, editor::ViewCamera* camera, const ui::FrameStats& stats, ViewSettings& view, int width, int height);

private:
    void sceneWindow(render::HotReloader& reloader, render::Renderer& renderer, effect::Library& library, editor::ViewCamera& camera, const ui::FrameStats& stats,
                     ViewSettings& view, int height);
    // Switches and post passes' values, with undo, saved into the pipeline file.
    void pipelineSection(render::HotReloader& reloader, render::Renderer& renderer, effect::Library& library, ViewSettings& view);
    // The generated inspector over `material` (library key `key`), each change an undo step of `document`
    // (the file it belongs to) and an unsaved edit. Returns the names changed.
    std::vector<std::string> inspectWithUndo(render::HotReloader& reloader, const std::string& key, effect::Material& material, const std::string& label,
                                             const std::string& document);
    void outlinerWindow(render::Renderer& renderer, int height);
    void materialWindow(render::HotReloader& reloader, render::Renderer& renderer, effect::Library& library, int width, int height);
    void materialActions(const std::string& key, effect::Library& library);
    // "Save as" a variant (extends the original) or a copy, into a new file the selected object then uses.
    void saveAsActions(const std::string& key, render::Renderer& renderer, effect::Library& library);
    // Play, pause, scrub, speed and which animation each model plays (shown when a model has animations).
    void timelineWindow(render::Renderer& renderer, ui::Playback& playback, int width, int height);
    void reloadWindow(const render::HotReloader& reloader, int width, int height);

    ui::MaterialEdits& mEdits;
    ui::SceneEditor& mSceneEditor;
    std::string mSelected;
    ui::Timeline mTimeline;  // library key of the material shown on the right
    int mFollowed = -1;
    float mSideWidth = 370.0f;  // this frame's side panel width     // the outliner's selected object the material panel last followed
    std::pair<std::string, std::string> mTextureSlot;
    std::string mSaveAsFor;   // the material mSaveAsPath was proposed for
    char mSaveAsPath[256] = {};
    std::string mMessage;   // result of the last save, handed to the toasts (takeMessage), not a line that pushes the panel's rows down
    bool mMessageIsError = false;
};

}  // namespace tessera::game
