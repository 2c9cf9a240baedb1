#include "app.hpp"

#include <imgui.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "tessera/asset/image_data.hpp"
#include "tessera/render/present.hpp"
#include "tessera/ui/material_edits.hpp"
#include "tessera/ui/quit_prompt.hpp"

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
    mView.quality = options.quality;
    mQualityFallback = options.qualityFallback;
    mPanels.select(options.material);
    // "Save as scene" of a model viewed on its own writes its material edits as the placement's overrides.
    mSceneEditor.setModelOverrides([this] {
        std::vector<editor::ModelOverride> out;
        render::Renderer* renderer = mReloader.renderer();
        if (!renderer || !mReloader.library()) return out;
        for (const render::ModelInstance& m : renderer->scene().models())
            if (m.data && m.object < renderer->scene().desc().objects.size()) {
                auto some = mEdits.modelOverrides(*m.data, renderer->scene().desc().objects[m.object].name, *mReloader.library());
                out.insert(out.end(), some.begin(), some.end());
            }
        return out;
    });
}

int App::run() {
    const double start = mWindow.seconds();
    double last = start;
    int frames = 0;
    while (true) {
        if (mWindow.shouldClose()) {
            // The close button or Esc with unsaved edits: ask first (the prompt is an ImGui modal).
            if (mQuitConfirmed || !unsaved() || !mOptions.screenshot.empty()) break;
            mWindow.cancelClose();
            mQuitAsked = true;
        }
        const auto frameStart = Clock::now();
        mWindow.pollEvents();
        const double now = mWindow.seconds();
        handleKeys();
        hotReload();
        updateCamera(now - last);
        mView.playback.advance(now - last);
        last = now;
        const int width = mWindow.framebufferWidth();
        const int height = mWindow.framebufferHeight();
        if (width <= 0 || height <= 0) continue;  // minimised: nothing to draw into
        gl::StateTracker& state = drawFrame(width, height, mView.playback.time);
        if (!mOptions.screenshot.empty() && ++frames >= mOptions.frames) return writeScreenshot(state, width, height, mOptions.screenshot) ? 0 : 1;
        if (mScreenshotWanted) takeScreenshot(state, width, height);
        mWindow.swapBuffers();
        mStats.addFrame(millisecondsSince(frameStart));
    }
    return 0;
}

bool App::pressed(platform::Key key) const {
    return mWindow.input().isDown(key) && !mWasDown[static_cast<std::size_t>(key)];
}

void App::handleKeys() {
    const platform::InputState& input = mWindow.input();
    const bool typing = mUi.wantsTextInput();
    if (pressed(platform::Key::Escape) && !mUi.wantsKeyboard()) mWindow.requestClose();
    if (pressed(platform::Key::F1)) mShowPanels = !mShowPanels;
    if (pressed(platform::Key::F5)) {
        // Everything from the files, as if they had all changed.
        asset::FileChanges all;
        all.overflow = true;
        (void)mReloader.apply(all);
        // The renderer may be new: the editor follows it before a shortcut below edits the scene.
        mSceneEditor.attach(mReloader.renderer(), mReloader.generation(), mReloader.roots());
    }
    if (pressed(platform::Key::F12)) {
        // F12: the view as the player sees it, without panels, gizmo or overlays; Shift+F12: the window as it is.
        mScreenshotWanted = true;
        mScreenshotWithUi = mWindow.input().isDown(platform::Key::Shift);
    }
    // A left click on the view (not on a panel) picks; the right button is the camera's.
    if (input.leftMouse && !mLeftWasDown && !mUi.wantsMouse() && !mLooking && !mSceneEditor.gizmoHasMouse() && !input.isDown(platform::Key::Alt))
        mClickPending = true;
    mLeftWasDown = input.leftMouse;
    // The gizmo: 1 move, 2 rotate, 3 scale, 4 world / local axes.
    if (!typing && !input.isDown(platform::Key::Control)) {
        ui::GizmoMode mode = mSceneEditor.gizmoMode();
        ui::GizmoSpace space = mSceneEditor.gizmoSpace();
        if (pressed(platform::Key::Digit1)) mode = ui::GizmoMode::Translate;
        if (pressed(platform::Key::Digit2)) mode = ui::GizmoMode::Rotate;
        if (pressed(platform::Key::Digit3)) mode = ui::GizmoMode::Scale;
        if (pressed(platform::Key::Digit4)) space = space == ui::GizmoSpace::World ? ui::GizmoSpace::Local : ui::GizmoSpace::World;
        mSceneEditor.setGizmo(mode, space);
    }
    if (!typing && input.isDown(platform::Key::Control)) {
        const bool shift = input.isDown(platform::Key::Shift);
        if (pressed(platform::Key::Z)) (void)(shift ? mSceneEditor.redo() : mSceneEditor.undo());
        if (pressed(platform::Key::Y)) (void)mSceneEditor.redo();
        if (pressed(platform::Key::S) && mSceneEditor.dirty()) (void)mSceneEditor.save();
        if (pressed(platform::Key::D)) (void)mSceneEditor.run(editor::SceneEditing::Command::Duplicate);
    }
    if (!typing && !mUi.wantsKeyboard()) {
        if (pressed(platform::Key::Delete)) (void)mSceneEditor.run(editor::SceneEditing::Command::Delete);
        if (pressed(platform::Key::F2)) (void)mSceneEditor.run(editor::SceneEditing::Command::Rename);
        // F frames the selection (everything when nothing is selected), Home everything.
        const bool frameSelection = pressed(platform::Key::F) && !input.isDown(platform::Key::Control);
        if ((frameSelection || pressed(platform::Key::Home)) && mCamera) {
            std::optional<asset::Bounds> box = frameSelection ? mSceneEditor.selectionBounds() : std::nullopt;
            if (!box) box = mSceneEditor.sceneBounds();
            if (box)
                mCamera->frame((box->min + box->max) * 0.5f, 0.5f * glm::length(box->max - box->min),
                               static_cast<float>(mWindow.framebufferWidth()) / static_cast<float>(std::max(1, mWindow.framebufferHeight())));
        }
    }
    for (std::size_t i = 0; i < mWasDown.size(); ++i) mWasDown[i] = input.down[i];
}

void App::hotReload() {
    if (mWatcher) (void)mReloader.poll(*mWatcher);
    if (mReloader.reloads() == mSeenReloads || !mReloader.library()) return;
    mSeenReloads = mReloader.reloads();
    // What was rebuilt, and in how long (a failed reload keeps the last good frame and says why below).
    if (!mReloader.history().empty()) {
        const render::ReloadRecord& r = mReloader.history().back();
        char ms[32];
        std::snprintf(ms, sizeof ms, "%.0f ms", r.milliseconds);
        mToasts.push((r.ok ? "reloaded " : "reload failed: ") + r.what + (r.ok ? " in " + std::string(ms) : std::string()), !r.ok, mWindow.seconds());
    }
    // Rebuilt materials were read back from their files: put the unsaved inspector edits back on top.
    mEdits.reapply(*mReloader.library());
}

void App::updateCamera(double seconds) {
    render::Renderer* renderer = mReloader.renderer();
    if (!renderer) return;
    if (!mCamera) {
        const std::optional<asset::Bounds> scene = mSceneEditor.sceneBounds();
        mCamera = std::make_unique<editor::ViewCamera>(renderer->scene().desc().camera, scene ? 0.5f * glm::length(scene->max - scene->min) : 0.0f);
    }
    const platform::InputState& input = mWindow.input();
    // A drag that starts over a panel belongs to the panel; one that starts over the scene keeps its camera
    // move even when the cursor crosses a panel. Right button: fly; middle button or Alt + left: orbit (Shift: pan).
    const bool wasLooking = mLooking;
    if (!input.rightMouse) mLooking = false;
    else if (!mLooking && !mUi.wantsMouse()) mLooking = true;
    if (mLooking != wasLooking) mWindow.setCursorCaptured(mLooking);
    const bool alt = input.isDown(platform::Key::Alt);
    const bool orbitButton = input.middleMouse || (alt && input.leftMouse);
    if (!orbitButton) mDrag = editor::ViewInput::Drag::None;
    else if (mDrag == editor::ViewInput::Drag::None && !mUi.wantsMouse() && !mSceneEditor.gizmoHasMouse())
        mDrag = input.isDown(platform::Key::Shift) ? editor::ViewInput::Drag::Pan : editor::ViewInput::Drag::Orbit;
    editor::ViewInput view;
    view.drag = mLooking ? editor::ViewInput::Drag::Look : mDrag;
    view.dx = input.mouseDeltaX;
    view.dy = input.mouseDeltaY;
    view.scroll = mUi.wantsMouse() && view.drag == editor::ViewInput::Drag::None ? 0.0 : input.scroll;
    if (!mUi.wantsKeyboard()) {
        using platform::Key;
        const auto axis = [&](Key plus, Key minus) { return (input.isDown(plus) ? 1.0f : 0.0f) - (input.isDown(minus) ? 1.0f : 0.0f); };
        view.move = {axis(Key::D, Key::A), axis(Key::E, Key::Q), axis(Key::W, Key::S)};
        view.fast = input.isDown(Key::Shift);
        view.modifier = input.isDown(Key::Control) || alt || input.isDown(Key::Super);
    }
    mCamera->update(view, seconds, static_cast<float>(mWindow.framebufferHeight()));
    describe::Camera camera = renderer->scene().desc().camera;
    mCamera->apply(camera);  // also onto a renderer that a reload just replaced
    renderer->scene().setCamera(camera);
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
        // The view alone is in the window now: the panels and the gizmo draw over it below.
        if (mScreenshotWanted && !mScreenshotWithUi) takeScreenshot(state, width, height);
    } else {
        render::clearDefaultFramebuffer(state, width, height);
    }
    mSceneEditor.attach(renderer, mReloader.generation(), mReloader.roots());
    mSceneEditor.autosave(mWindow.seconds());
    // Every new renderer (a load, a reload) draws with the chosen quality preset.
    if (renderer && mQualityGeneration != mReloader.generation()) {
        mQualityGeneration = mReloader.generation();
        Diagnostics q = renderer->setQuality(mView.quality);
        if (q.hasErrors() && mQualityFallback && mView.quality != "high") q = renderer->setQuality("high");
        if (!q.empty()) mToasts.push(q.str(), q.hasErrors(), mWindow.seconds());
    }
    if (std::vector<std::string> dropped = mWindow.takeDroppedFiles(); !dropped.empty() && renderer) {
        // An image dropped on a texture slot of the material panel goes into that slot; models go into the scene.
        const auto& [key, slot] = mPanels.textureSlot();
        if (!slot.empty() && mReloader.library()) {
            for (auto it = dropped.begin(); it != dropped.end();) {
                const std::string extension = ui::lowerExtension(*it);
                if (extension != ".png" && extension != ".jpg" && extension != ".jpeg" && extension != ".tga" && extension != ".hdr") {
                    ++it;
                    continue;
                }
                const Diagnostics d = ui::assignTexture(mReloader, key, slot, *it, mEdits, mSceneEditor.history());
                mToasts.push(d.hasErrors() ? "cannot use " + *it + ": " + d.str() : slot + " of " + key + " = " + std::filesystem::path(*it).filename().string(),
                             d.hasErrors(), mWindow.seconds());
                it = dropped.erase(it);
            }
        }
        if (!dropped.empty()) (void)mSceneEditor.dropFiles(dropped, renderer->scene().desc().camera);
    }
    if (renderer) {
        // A click on the view picks what is under it (answered a frame or two later, without a stall).
        if (const std::optional<int> picked = renderer->pickResult()) {
            if (*picked >= 0) mSceneEditor.selectObject(static_cast<std::size_t>(*picked));
            else mSceneEditor.clearSelection();
        }
        if (mClickPending) {
            renderer->requestPick(static_cast<int>(mWindow.input().mouseX), static_cast<int>(mWindow.input().mouseY));
            state.bindFramebuffer(0);  // the panels draw onto the window again
            state.viewport(0, 0, width, height);
        }
    }
    mClickPending = false;
    if (renderer && !mOptions.select.empty() && !mSelectionApplied) {
        mSelectionApplied = true;
        const auto& objects = renderer->scene().desc().objects;
        for (std::size_t i = 0; i < objects.size(); ++i)
            if (objects[i].name == mOptions.select) mSceneEditor.selectObject(i);
    }
    mUi.beginFrame();
    if (renderer && mShowPanels) {
        const float aspect = static_cast<float>(width) / static_cast<float>(std::max(1, height));
        const describe::Camera& camera = renderer->scene().desc().camera;
        mSceneEditor.manipulate(camera.projection(aspect) * camera.view(), width, height);
    }
    if (mShowPanels || !renderer) mPanels.draw(mReloader, mCamera.get(), mStats, mView, width, height);
    if (auto message = mSceneEditor.takeMessage()) mToasts.push(message->first, message->second, mWindow.seconds());
    if (auto message = mPanels.takeMessage()) mToasts.push(message->first, message->second, mWindow.seconds());
    if (mQuitAsked) quitPrompt();
    mToasts.draw(mWindow.seconds(), width, height);
    mUi.endFrame(state);
    return state;
}

void App::quitPrompt() {
    switch (mQuitPrompt.draw(ui::unsavedWork(mSceneEditor.history(), mEdits))) {
        case ui::QuitPrompt::Choice::None: return;
        case ui::QuitPrompt::Choice::SaveAll: {
            bool ok = !mSceneEditor.dirty() || !mSceneEditor.save().hasErrors();
            if (effect::Library* library = mReloader.library()) {
                for (const std::string& key : mEdits.materials())
                    if (ui::MaterialEdits::saveable(key)) {
                        const bool saved = !mEdits.save(key, *library).hasErrors();
                        if (saved) mSceneEditor.history().markSaved(key);
                        ok = saved && ok;
                    }
                if (render::Renderer* renderer = mReloader.renderer(); renderer && mSceneEditor.history().dirty(renderer->frame().pipeline().path))
                    ok = !mPanels.savePipeline(*renderer, *library).hasErrors() && ok;
            }
            mQuitAsked = false;
            if (ok) {
                mQuitConfirmed = true;
                mWindow.requestClose();
            } else {
                mToasts.push("not everything could be saved; nothing quit", true, mWindow.seconds());
            }
            return;
        }
        case ui::QuitPrompt::Choice::Quit:
            mSceneEditor.discardEdits();
            mQuitConfirmed = true;
            mQuitAsked = false;
            mWindow.requestClose();
            return;
        case ui::QuitPrompt::Choice::Cancel: mQuitAsked = false; return;
    }
}

void App::takeScreenshot(gl::StateTracker& state, int width, int height) {
    mScreenshotWanted = false;
    char stamp[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    std::error_code ec;
    std::filesystem::create_directories("screenshots", ec);
    const std::string path = (std::filesystem::absolute("screenshots") / ("tessera-" + std::string(stamp) + ".png")).string();
    const bool ok = writeScreenshot(state, width, height, path);
    mToasts.push(ok ? "screenshot " + path : "cannot write " + path, !ok, mWindow.seconds());
}

bool App::writeScreenshot(gl::StateTracker& state, int width, int height, const std::string& path) const {
    const asset::ImageData rgba = render::readDefaultFramebuffer(state, width, height);
    // The window is opaque: RGB keeps the file a quarter smaller.
    asset::ImageData image = rgba;
    image.channels = 3;
    image.bytes.clear();
    image.bytes.reserve(rgba.bytes.size() / 4 * 3);
    for (std::size_t i = 0; i < rgba.bytes.size(); i += 4)
        for (std::size_t c = 0; c < 3; ++c) image.bytes.push_back(rgba.bytes[i + c]);
    if (!asset::writePng(path, image)) {
        mLogger.error("cannot write the screenshot " + path);
        return false;
    }
    mLogger.info("wrote " + path);
    return true;
}

}  // namespace tessera::game
