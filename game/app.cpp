#include "app.hpp"

#include <chrono>

#include "tessera/asset/image_data.hpp"
#include "tessera/render/present.hpp"

namespace tessera::game {

namespace {
using Clock = std::chrono::steady_clock;
double millisecondsSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }
}  // namespace

App::App(const GameOptions& options, platform::WindowContext& window, render::HotReloader& reloader, asset::FileWatcher* watcher,
         ui::ImGuiLayer& ui, const Logger& logger)
    : mOptions(options), mWindow(window), mReloader(reloader), mWatcher(watcher), mUi(ui), mLogger(logger) {
    mView.vsync = options.vsync;
    mVsyncApplied = options.vsync;  // the window was created with it
    mShowPanels = options.panels;
    mPanels.select(options.material);
}

int App::run() {
    const double start = mWindow.seconds();
    double last = start;
    int frames = 0;
    while (!mWindow.shouldClose()) {
        const auto frameStart = Clock::now();
        mWindow.pollEvents();
        const double now = mWindow.seconds();
        handleKeys();
        hotReload();
        updateCamera(now - last);
        last = now;
        const int width = mWindow.framebufferWidth();
        const int height = mWindow.framebufferHeight();
        if (width <= 0 || height <= 0) continue;  // minimised: nothing to draw into
        gl::StateTracker& state = drawFrame(width, height, now - start);
        if (!mOptions.screenshot.empty() && ++frames >= mOptions.frames) return writeScreenshot(state, width, height) ? 0 : 1;
        mWindow.swapBuffers();
        mStats.addFrame(millisecondsSince(frameStart));
    }
    return 0;
}

void App::handleKeys() {
    const platform::InputState& input = mWindow.input();
    if (input.isDown(platform::Key::Escape) && !mUi.wantsKeyboard()) mWindow.requestClose();
    const bool f1 = input.isDown(platform::Key::F1), f5 = input.isDown(platform::Key::F5);
    if (f1 && !mF1WasDown) mShowPanels = !mShowPanels;
    if (f5 && !mF5WasDown) {
        // Everything from the files, as if they had all changed.
        asset::FileChanges all;
        all.overflow = true;
        (void)mReloader.apply(all);
    }
    mF1WasDown = f1;
    mF5WasDown = f5;
}

void App::hotReload() {
    if (mWatcher) (void)mReloader.poll(*mWatcher);
    if (mReloader.reloads() == mSeenReloads || !mReloader.library()) return;
    mSeenReloads = mReloader.reloads();
    // Rebuilt materials were read back from their files: put the unsaved inspector edits back on top.
    mEdits.reapply(*mReloader.library());
}

void App::updateCamera(double seconds) {
    render::Renderer* renderer = mReloader.renderer();
    if (!renderer) return;
    if (!mCamera) mCamera = std::make_unique<CameraController>(renderer->scene().camera);
    platform::InputState input = mWindow.input();
    // A drag that starts over a panel belongs to the panel; one that starts over the scene keeps looking
    // even when the cursor crosses a panel.
    const bool wasLooking = mLooking;
    if (!input.rightMouse) mLooking = false;
    else if (!mLooking && !mUi.wantsMouse()) mLooking = true;
    if (mLooking != wasLooking) mWindow.setCursorCaptured(mLooking);
    if (mUi.wantsMouse() && !mLooking) input.scroll = 0.0;
    if (mUi.wantsKeyboard()) input.down = {};
    mCamera->update(input, mLooking, seconds);
    mCamera->apply(renderer->scene().camera);  // also onto a renderer that a reload just replaced
}

gl::StateTracker& App::drawFrame(int width, int height, double time) {
    if (mView.vsync != mVsyncApplied) {
        mWindow.setVsync(mView.vsync);
        mVsyncApplied = mView.vsync;
    }
    render::Renderer* renderer = mReloader.renderer();
    gl::StateTracker& state = mReloader.state();
    if (renderer) {
        render::FrameSettings settings;
        settings.width = width;
        settings.height = height;
        settings.time = static_cast<float>(time);
        settings.wireframe = mView.wireframe;
        settings.timing = mView.timing ? render::TimingMode::Queries : render::TimingMode::Off;
        // settings.ui stays empty: the panels draw onto the window after the blit, not into the pipeline's target.
        renderer->render(settings);
        render::presentToDefaultFramebuffer(*renderer, width, height);
    } else {
        render::clearDefaultFramebuffer(state, width, height);
    }
    mUi.beginFrame();
    if (mShowPanels || !renderer) mPanels.draw(mReloader, mCamera.get(), mStats, mView, width, height);
    mUi.endFrame(state);
    return state;
}

bool App::writeScreenshot(gl::StateTracker& state, int width, int height) const {
    const asset::ImageData rgba = render::readDefaultFramebuffer(state, width, height);
    // The window is opaque: RGB keeps the file a quarter smaller.
    asset::ImageData image = rgba;
    image.channels = 3;
    image.bytes.clear();
    image.bytes.reserve(rgba.bytes.size() / 4 * 3);
    for (std::size_t i = 0; i < rgba.bytes.size(); i += 4)
        for (std::size_t c = 0; c < 3; ++c) image.bytes.push_back(rgba.bytes[i + c]);
    if (!asset::writePng(mOptions.screenshot, image)) {
        mLogger.error("cannot write the screenshot " + mOptions.screenshot);
        return false;
    }
    mLogger.info("wrote " + mOptions.screenshot);
    return true;
}

}  // namespace tessera::game
