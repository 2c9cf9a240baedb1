#pragma once
// ImGui frames driven by a test: a context with no window and no GL (the font atlas built on the CPU), the
// mouse put where the test says, one frame per call. Widgets and gizmos run their real input paths.
#include <imgui.h>

#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/ui/gizmo.hpp"

namespace tessera::testing {

class ImGuiFrames {
public:
    ImGuiFrames() {
        mContext = ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.DisplaySize = ImVec2(1280.0f, 720.0f);
        io.DeltaTime = 1.0f / 60.0f;
        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // builds the atlas (no texture is made)
    }
    ~ImGuiFrames() { ImGui::DestroyContext(mContext); }
    ImGuiFrames(const ImGuiFrames&) = delete;
    ImGuiFrames& operator=(const ImGuiFrames&) = delete;
    void frame(const glm::vec2& mouse, bool down, const std::function<void()>& body, bool ctrl = false) {
        ImGuiIO& io = ImGui::GetIO();
        io.KeyCtrl = ctrl;
        io.MousePos = ImVec2(mouse.x, mouse.y);  // floored by NewFrame (mousePixel)
        io.MouseDown[0] = down;
        ImGui::NewFrame();
        body();
        ImGui::Render();
    }

private:
    ImGuiContext* mContext = nullptr;
};

// ImGui floors the mouse to whole pixels (NewFrame): where a test's cursor really is.
inline glm::vec2 mousePixel(const glm::vec2& p) { return glm::floor(p); }

// The angle a cursor swept around a ring along `path` (whole pixels), step by step as a drag follows it:
// what a rotate drag must turn.
inline float sweptAngle(const ui::GizmoView& view, const glm::vec3& centre, const glm::vec3& axis, const std::vector<glm::vec2>& path) {
    float total = 0.0f;
    std::optional<float> last;
    for (const glm::vec2& p : path) {
        const std::optional<float> a = ui::ringAngleUnder(view, centre, axis, mousePixel(p));
        if (!a) continue;
        if (last) total += std::remainder(*a - *last, 6.28318530718f);
        last = a;
    }
    return total;
}

}  // namespace tessera::testing
