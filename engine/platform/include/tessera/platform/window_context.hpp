#pragma once
// The GLFW window backend and the input it collects. The game reads input from here, never from GLFW.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "tessera/platform/context.hpp"

struct GLFWwindow;  // for ImGui's GLFW backend in engine/ui; nothing outside this module includes GLFW

namespace tessera::platform {

enum class Key { W, A, S, D, Q, E, Shift, Escape, F1, F5, Space, F12, Control, Z, Y, Digit1, Digit2, Digit3, Digit4, Alt, Super, F, Home, Delete, F2, Count };

struct InputState {
    std::array<bool, static_cast<std::size_t>(Key::Count)> down{};
    bool rightMouse = false;
    bool leftMouse = false;
    bool middleMouse = false;
    double mouseX = 0.0;  // the cursor in framebuffer pixels, top-left origin
    double mouseY = 0.0;
    double mouseDeltaX = 0.0;
    double mouseDeltaY = 0.0;
    double scroll = 0.0;  // accumulated since the last pollEvents()

    [[nodiscard]] bool isDown(Key key) const { return down[static_cast<std::size_t>(key)]; }
};

struct WindowOptions {
    int width = 1280;
    int height = 720;
    std::string title = "Tessera";
    bool vsync = true;
    bool debug = true;
};

class WindowContext final : public Context {
public:
    ~WindowContext() override;
    void makeCurrent() override;
    [[nodiscard]] GlProcLoader procLoader() const override;
    [[nodiscard]] Backend backend() const override { return Backend::Window; }
    [[nodiscard]] std::string description() const override { return "glfw"; }
    [[nodiscard]] bool headless() const override { return false; }

    [[nodiscard]] bool shouldClose() const;
    void requestClose();
    void cancelClose();  // the close button or Esc was answered "cancel" (unsaved edits)
    void pollEvents();
    void swapBuffers();
    void setVsync(bool on);
    [[nodiscard]] int framebufferWidth() const;
    [[nodiscard]] int framebufferHeight() const;
    [[nodiscard]] double seconds() const;
    [[nodiscard]] const InputState& input() const { return mInput; }
    // Files dropped onto the window since the last call (absolute paths, in drop order).
    [[nodiscard]] std::vector<std::string> takeDroppedFiles();
    // The monitor's content scale (1 on a 96 dpi display, 2 on a "retina" one): what the UI is scaled by.
    [[nodiscard]] float contentScale() const;
    // Mouse capture while looking around.
    void setCursorCaptured(bool captured);
    [[nodiscard]] GLFWwindow* native() const { return mWindow; }

    static Result<std::unique_ptr<WindowContext>> create(const WindowOptions& options, const Logger& logger);
    // True when a display server is reachable ($DISPLAY or $WAYLAND_DISPLAY set and GLFW initialises).
    static bool displayAvailable();

private:
    explicit WindowContext(GLFWwindow* window) : mWindow(window) {}
    GLFWwindow* mWindow = nullptr;
    InputState mInput;
    double mLastX = 0.0;
    double mLastY = 0.0;
    bool mHaveLast = false;
    double mScrollAccumulator = 0.0;
    std::vector<std::string> mDropped;
    friend void scrollCallback(GLFWwindow*, double, double);
    friend void dropCallback(GLFWwindow*, int, const char**);
};

}  // namespace tessera::platform
