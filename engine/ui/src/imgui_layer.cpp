#include "tessera/ui/imgui_layer.hpp"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

namespace tessera::ui {

Result<std::unique_ptr<ImGuiLayer>> ImGuiLayer::create(GLFWwindow* window) {
    using R = Result<std::unique_ptr<ImGuiLayer>>;
    IMGUI_CHECKVERSION();
    std::unique_ptr<ImGuiLayer> layer(new ImGuiLayer());
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // panel placement comes from code, not from a file written next to the data
    ImGui::StyleColorsDark();
    ImGui::GetStyle().WindowRounding = 4.0f;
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

}  // namespace tessera::ui
