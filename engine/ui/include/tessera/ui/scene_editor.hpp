#pragma once
// The scene editor: an outliner of the camera, lights and objects, the selected item's inspector, undo/redo of
// every change it makes (editor/edit_history.hpp) and saving those changes into the scene file
// (editor/scene_save.hpp), comments and layout kept. Edits go to the live scene of whatever renderer is
// attached; a hot reload that replaces the renderer gets them back on top when the file's objects and lights
// are still the same ones, and says so when it cannot.
#include <optional>
#include <string>

#include "tessera/editor/edit_history.hpp"
#include "tessera/editor/scene_save.hpp"
#include "tessera/render/renderer.hpp"

namespace tessera::ui {

class SceneEditor {
public:
    // Every frame, before drawing: the renderer now in use (null while the scene does not load) and its
    // generation (HotReloader::generation(): a new renderer may sit where the old one was freed).
    void attach(render::Renderer* renderer, std::uint64_t generation, const asset::AssetRoots& roots);
    // The outliner and inspector (inside a window the caller began). `view`: the camera the player looks
    // through, which "use this view" records as the scene's camera.
    void draw(const describe::Camera& view);
    bool undo();
    bool redo();
    [[nodiscard]] Diagnostics save();
    [[nodiscard]] bool dirty() const { return mHistory.dirty(); }
    [[nodiscard]] const editor::EditHistory& history() const { return mHistory; }
    // The last save's or reload's outcome, once (for a toast); empty when there is nothing new.
    [[nodiscard]] std::optional<std::pair<std::string, bool>> takeMessage();

    // Edits as the UI makes them (public so tests and tools drive the same paths the widgets do).
    void setTransform(std::size_t object, const describe::Transform& to, bool merge = true);
    void setLight(std::size_t light, const describe::Light& to, bool merge = true);
    void setSceneCamera(const describe::Camera& to);

private:
    void drawInspector(const describe::Camera& view);
    void remember();  // copies the edited state (re-applied after a reload)
    [[nodiscard]] describe::SceneDesc editedScene() const;

    render::Renderer* mRenderer = nullptr;
    std::uint64_t mGeneration = ~std::uint64_t{0};
    std::string mScenePath;          // as the scene names itself (messages)
    std::string mSceneFile;          // resolved (what is written)
    describe::SceneDesc mSaved;      // the scene as its file says
    describe::SceneDesc mEdited;     // objects, lights and camera as edited (what a reload gets back)
    describe::Camera mCamera;        // the scene's camera as edited (the player's view is not it)
    editor::SceneOrigins mOrigins;
    std::size_t mFileLights = 0;
    editor::EditHistory mHistory;
    enum class Kind { None, Camera, Light, Object } mKind = Kind::None;
    std::size_t mIndex = 0;
    std::string mMessage;
    bool mMessageIsError = false;
    bool mMessageNew = false;
};

}  // namespace tessera::ui
