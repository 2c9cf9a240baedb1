#pragma once
#include <string>
// Dear ImGui on a GLFW window: context, platform and renderer backends, one frame at a time. The UI draws over
// whatever is bound when endFrame() runs (the default framebuffer, after the scene was blitted there).
#include <memory>

#include "tessera/core/result.hpp"
#include "tessera/gl/render_state.hpp"

struct GLFWwindow;

namespace tessera::ui {

class ImGuiLayer {
public:
    // `window` comes from platform::WindowContext::native(); its GL context must be current.
    // `scale` sizes the UI for the display (platform::WindowContext::contentScale, or --ui-scale): fonts and
    // every padding and spacing grow with it.
    [[nodiscard]] static Result<std::unique_ptr<ImGuiLayer>> create(GLFWwindow* window, float scale = 1.0f);
    ~ImGuiLayer();
    ImGuiLayer(const ImGuiLayer&) = delete;
    ImGuiLayer& operator=(const ImGuiLayer&) = delete;

    void beginFrame();
    // Renders the frame's UI, then tells the engine's state tracker that GL state changed behind its back.
    void endFrame(gl::StateTracker& state);
    // The UI has the mouse or keyboard (a hovered panel, a text field): the camera should not react.
    [[nodiscard]] bool wantsMouse() const;
    [[nodiscard]] bool wantsKeyboard() const;
    // A text field is being typed into: shortcuts (Ctrl+Z, F12) are the field's.
    [[nodiscard]] bool wantsTextInput() const;
    // Where the panel layout is remembered (empty: nowhere).
    [[nodiscard]] static std::string settingsPath();
    [[nodiscard]] const std::string& iniPath() const { return mIniPath; }

private:
    ImGuiLayer() = default;
    bool mPlatformReady = false;
    bool mRendererReady = false;
    std::string mIniPath;
};

}  // namespace tessera::ui
