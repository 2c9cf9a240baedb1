#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdlib>

#include "tessera/platform/window_context.hpp"

namespace tessera::platform {

void scrollCallback(GLFWwindow* window, double /*x*/, double y) {
    auto* self = static_cast<WindowContext*>(glfwGetWindowUserPointer(window));
    if (self) self->mScrollAccumulator += y;
}

void dropCallback(GLFWwindow* window, int count, const char** paths) {
    auto* self = static_cast<WindowContext*>(glfwGetWindowUserPointer(window));
    if (!self) return;
    for (int i = 0; i < count; ++i)
        if (paths[i]) self->mDropped.emplace_back(paths[i]);
}

namespace {
GlProc glfwProc(const char* name) { return glfwGetProcAddress(name); }

int glfwKey(Key key) {
    switch (key) {
        case Key::W: return GLFW_KEY_W;
        case Key::A: return GLFW_KEY_A;
        case Key::S: return GLFW_KEY_S;
        case Key::D: return GLFW_KEY_D;
        case Key::Q: return GLFW_KEY_Q;
        case Key::E: return GLFW_KEY_E;
        case Key::Shift: return GLFW_KEY_LEFT_SHIFT;
        case Key::Escape: return GLFW_KEY_ESCAPE;
        case Key::F1: return GLFW_KEY_F1;
        case Key::F5: return GLFW_KEY_F5;
        case Key::Space: return GLFW_KEY_SPACE;
        case Key::F12: return GLFW_KEY_F12;
        case Key::Control: return GLFW_KEY_LEFT_CONTROL;
        case Key::Z: return GLFW_KEY_Z;
        case Key::Y: return GLFW_KEY_Y;
        case Key::Digit1: return GLFW_KEY_1;
        case Key::Digit2: return GLFW_KEY_2;
        case Key::Digit3: return GLFW_KEY_3;
        case Key::Digit4: return GLFW_KEY_4;
        case Key::Alt: return GLFW_KEY_LEFT_ALT;
        case Key::Super: return GLFW_KEY_LEFT_SUPER;
        case Key::F: return GLFW_KEY_F;
        case Key::Home: return GLFW_KEY_HOME;
        case Key::Delete: return GLFW_KEY_DELETE;
        case Key::F2: return GLFW_KEY_F2;
        case Key::Count: break;
    }
    return GLFW_KEY_UNKNOWN;
}
}  // namespace

WindowContext::~WindowContext() {
    if (mWindow) glfwDestroyWindow(mWindow);
    glfwTerminate();
}

void WindowContext::makeCurrent() { glfwMakeContextCurrent(mWindow); }
GlProcLoader WindowContext::procLoader() const { return &glfwProc; }
bool WindowContext::shouldClose() const { return glfwWindowShouldClose(mWindow) != 0; }
void WindowContext::requestClose() { glfwSetWindowShouldClose(mWindow, GLFW_TRUE); }
std::vector<std::string> WindowContext::takeDroppedFiles() {
    std::vector<std::string> out;
    out.swap(mDropped);
    return out;
}

float WindowContext::contentScale() const {
    float x = 1.0f, y = 1.0f;
    glfwGetWindowContentScale(mWindow, &x, &y);
    return std::max(x, y) > 0.0f ? std::max(x, y) : 1.0f;
}

void WindowContext::cancelClose() { glfwSetWindowShouldClose(mWindow, GLFW_FALSE); }
void WindowContext::swapBuffers() { glfwSwapBuffers(mWindow); }
void WindowContext::setVsync(bool on) { glfwSwapInterval(on ? 1 : 0); }
double WindowContext::seconds() const { return glfwGetTime(); }

int WindowContext::framebufferWidth() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(mWindow, &w, &h);
    return w;
}
int WindowContext::framebufferHeight() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(mWindow, &w, &h);
    return h;
}

void WindowContext::setCursorCaptured(bool captured) {
    glfwSetInputMode(mWindow, GLFW_CURSOR, captured ? GLFW_CURSOR_DISABLED : GLFW_CURSOR_NORMAL);
}

void WindowContext::pollEvents() {
    glfwPollEvents();
    for (std::size_t i = 0; i < mInput.down.size(); ++i)
        mInput.down[i] = glfwGetKey(mWindow, glfwKey(static_cast<Key>(i))) == GLFW_PRESS;
    mInput.down[static_cast<std::size_t>(Key::Control)] =
        mInput.down[static_cast<std::size_t>(Key::Control)] || glfwGetKey(mWindow, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
    mInput.down[static_cast<std::size_t>(Key::Shift)] =
        mInput.down[static_cast<std::size_t>(Key::Shift)] || glfwGetKey(mWindow, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    mInput.down[static_cast<std::size_t>(Key::Alt)] =
        mInput.down[static_cast<std::size_t>(Key::Alt)] || glfwGetKey(mWindow, GLFW_KEY_RIGHT_ALT) == GLFW_PRESS;
    mInput.down[static_cast<std::size_t>(Key::Super)] =
        mInput.down[static_cast<std::size_t>(Key::Super)] || glfwGetKey(mWindow, GLFW_KEY_RIGHT_SUPER) == GLFW_PRESS;
    mInput.rightMouse = glfwGetMouseButton(mWindow, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    mInput.middleMouse = glfwGetMouseButton(mWindow, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
    mInput.leftMouse = glfwGetMouseButton(mWindow, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(mWindow, &x, &y);
    // Cursor positions are in window units; on a scaled display the framebuffer has more pixels.
    int windowWidth = 1, windowHeight = 1, fbWidth = 1, fbHeight = 1;
    glfwGetWindowSize(mWindow, &windowWidth, &windowHeight);
    glfwGetFramebufferSize(mWindow, &fbWidth, &fbHeight);
    mInput.mouseX = x * fbWidth / std::max(1, windowWidth);
    mInput.mouseY = y * fbHeight / std::max(1, windowHeight);
    mInput.mouseDeltaX = mHaveLast ? x - mLastX : 0.0;
    mInput.mouseDeltaY = mHaveLast ? y - mLastY : 0.0;
    mLastX = x;
    mLastY = y;
    mHaveLast = true;
    mInput.scroll = mScrollAccumulator;
    mScrollAccumulator = 0.0;
}

bool WindowContext::displayAvailable() {
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!x11 || !*x11) && (!wayland || !*wayland)) return false;
    if (!glfwInit()) return false;
    glfwTerminate();
    return true;
}

Result<std::unique_ptr<WindowContext>> WindowContext::create(const WindowOptions& options, const Logger& logger) {
    using R = Result<std::unique_ptr<WindowContext>>;
    keepAllocatorWarm();
    if (!glfwInit()) return R::failure({"glfw"}, "glfwInit failed (no display?)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
    GLFWwindow* window = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        return R::failure({"glfw"}, "cannot create a window with an OpenGL 4.5 core context");
    }
    std::unique_ptr<WindowContext> context(new WindowContext(window));
    glfwSetWindowUserPointer(window, context.get());
    glfwSetScrollCallback(window, &scrollCallback);
    glfwSetDropCallback(window, &dropCallback);
    // A key or button pressed and released between two polls still reads as pressed once: at a few frames a
    // second (a software renderer) a tap of F12 or a click would otherwise be lost.
    glfwSetInputMode(window, GLFW_STICKY_KEYS, GLFW_TRUE);
    glfwSetInputMode(window, GLFW_STICKY_MOUSE_BUTTONS, GLFW_TRUE);
    context->makeCurrent();
    context->setVsync(options.vsync);
    logger.debug("GLFW window created");
    return R(std::move(context));
}

}  // namespace tessera::platform
