#pragma once
// The game loop: input -> camera, watched files -> hot reload, render -> window, panels on top.
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "tessera/editor/view_camera.hpp"
#include "options.hpp"
#include "panels.hpp"
#include "tessera/asset/file_watcher.hpp"
#include "tessera/gl/render_state.hpp"
#include "tessera/platform/window_context.hpp"
#include "tessera/render/hot_reload.hpp"
#include "tessera/ui/imgui_layer.hpp"
#include "tessera/ui/quit_prompt.hpp"
#include "tessera/ui/scene_editor.hpp"
#include "tessera/ui/toasts.hpp"

namespace tessera::game {

class App {
public:
    // `watcher` may be null (no hot reload). Everything passed in outlives the App.
    App(const GameOptions& options, platform::WindowContext& window, render::HotReloader& reloader, asset::FileWatcher* watcher,
        ui::ImGuiLayer& ui, const Logger& logger);
    // Runs until the window closes (or the screenshot is taken). Returns the process exit code.
    int run();

private:
    void handleKeys();
    // True on the frame `key` went down.
    [[nodiscard]] bool pressed(platform::Key key) const;
    // Unsaved edits of scene or materials: quitting asks first.
    [[nodiscard]] bool unsaved() const { return !ui::unsavedWork(mSceneEditor.history(), mEdits).empty(); }
    void quitPrompt();
    void takeScreenshot(gl::StateTracker& state, int width, int height);
    void hotReload();
    void updateCamera(double seconds);
    // Renders the scene and the panels into the window's back buffer; returns the state tracker it used.
    gl::StateTracker& drawFrame(int width, int height, double time);
    [[nodiscard]] bool writeScreenshot(gl::StateTracker& state, int width, int height, const std::string& path) const;

    const GameOptions& mOptions;
    platform::WindowContext& mWindow;
    render::HotReloader& mReloader;
    asset::FileWatcher* mWatcher;
    ui::ImGuiLayer& mUi;
    const Logger& mLogger;
    std::unique_ptr<editor::ViewCamera> mCamera;  // made from the scene's camera once it first loads
    ui::MaterialEdits mEdits;
    ui::FrameStats mStats;
    ui::SceneEditor mSceneEditor;
    ui::Toasts mToasts;
    ui::QuitPrompt mQuitPrompt;
    std::uint64_t mQualityGeneration = ~std::uint64_t{0};  // the renderer the quality preset was applied to
    bool mQualityFallback = false;  // GameOptions::qualityFallback
    Panels mPanels{mEdits, mSceneEditor};
    ViewSettings mView;
    std::uint64_t mSeenReloads = 0;
    bool mShowPanels = true;
    bool mLooking = false;  // the right button flies the view (a drag that began over the scene)
    editor::ViewInput::Drag mDrag = editor::ViewInput::Drag::None;  // middle button / Alt + left: orbit, with Shift: pan
    bool mVsyncApplied = true;
    std::array<bool, static_cast<std::size_t>(platform::Key::Count)> mWasDown{};
    bool mQuitAsked = false;      // the quit prompt is open
    bool mQuitConfirmed = false;  // "quit without saving" (or everything saved)
    bool mScreenshotWanted = false;
    bool mScreenshotWithUi = false;  // Shift+F12: with the panels (F12: the view alone)
    bool mSelectionApplied = false;  // --select
    bool mLeftWasDown = false;
    bool mClickPending = false;      // a click on the view: pick at the cursor this frame
};

}  // namespace tessera::game
