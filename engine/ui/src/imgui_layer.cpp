#include "tessera/ui/imgui_layer.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

namespace tessera::ui {

std::string ImGuiLayer::settingsPath() {
    std::filesystem::path dir;
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) dir = xdg;
    else if (const char* home = std::getenv("HOME"); home && *home) dir = std::filesystem::path(home) / ".config";
    else return {};
    dir /= "tessera";
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return {};
    return (dir / "imgui.ini").string();
}

Result<std::unique_ptr<ImGuiLayer>> ImGuiLayer::create(GLFWwindow* window, float scale) {
    using R = Result<std::unique_ptr<ImGuiLayer>>;
    IMGUI_CHECKVERSION();
    std::unique_ptr<ImGuiLayer> layer(new ImGuiLayer());
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    // Panel placement and sizes are remembered per user ($XDG_CONFIG_HOME/tessera/imgui.ini, else
    // ~/.config/tessera/imgui.ini), never in the project's folders; without a home they come from code.
    layer->mIniPath = settingsPath();
    io.IniFilename = layer->mIniPath.empty() ? nullptr : layer->mIniPath.c_str();
    ImGui::StyleColorsDark();
    ImGui::GetStyle().WindowRounding = 4.0f;
    if (scale > 0.0f && std::abs(scale - 1.0f) > 0.01f) {
        ImGui::GetStyle().ScaleAllSizes(scale);
        io.FontGlobalScale = scale;  // the default bitmap font, scaled (crisp enough up to 2x)
    }
    // Installs its callbacks and chains the ones the window context set (scroll), so both see the input.
    layer->mPlatformReady = ImGui_ImplGlfw_InitForOpenGL(window, true);
    if (!layer->mPlatformReady) return R::failure({"imgui"}, "ImGui GLFW backend failed to initialise");
    // The backend loads its own GL entry points (imgl3w inside libimgui.a), independent of glad.
    layer->mRendererReady = ImGui_ImplOpenGL3_Init("#version 450");
    if (!layer->mRendererReady) return R::failure({"imgui"}, "ImGui OpenGL 3 backend failed to initialise (GL loader)");
    return R(std::move(layer));
}

ImGuiLayer::~ImGuiLayer() {
    if (mRendererReady) ImGui_ImplOpenGL3_Shutdown();
    if (mPlatformReady) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void ImGuiLayer::beginFrame() {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

void ImGuiLayer::endFrame(gl::StateTracker& state) {
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    state.invalidate();  // the backend bound its own program, buffers, textures and blend state
}

bool ImGuiLayer::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool ImGuiLayer::wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }
bool ImGuiLayer::wantsTextInput() const { return ImGui::GetIO().WantTextInput; }

}  // namespace tessera::ui
