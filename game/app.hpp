#pragma once
// The game loop: input -> camera, watched files -> hot reload, render -> window, panels on top.
#include <memory>

#include "camera_controller.hpp"
#include "options.hpp"
#include "panels.hpp"
#include "tessera/asset/file_watcher.hpp"
#include "tessera/gl/render_state.hpp"
#include "tessera/platform/window_context.hpp"
#include "tessera/render/hot_reload.hpp"
#include "tessera/ui/imgui_layer.hpp"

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
    void hotReload();
    void updateCamera(double seconds);
    // Renders the scene and the panels into the window's back buffer; returns the state tracker it used.
    gl::StateTracker& drawFrame(int width, int height, double time);
    [[nodiscard]] bool writeScreenshot(gl::StateTracker& state, int width, int height) const;

    const GameOptions& mOptions;
    platform::WindowContext& mWindow;
    render::HotReloader& mReloader;
    asset::FileWatcher* mWatcher;
    ui::ImGuiLayer& mUi;
    const Logger& mLogger;
    std::unique_ptr<CameraController> mCamera;  // made from the scene's camera once it first loads
    ui::MaterialEdits mEdits;
    ui::FrameStats mStats;
    Panels mPanels{mEdits};
    ViewSettings mView;
    std::uint64_t mSeenReloads = 0;
    bool mShowPanels = true;
    bool mLooking = false;
    bool mVsyncApplied = true;
    bool mF1WasDown = false;
    bool mF5WasDown = false;
};

}  // namespace tessera::game
