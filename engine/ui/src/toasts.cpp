#include "tessera/ui/toasts.hpp"

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>

namespace tessera::ui {

void Toasts::push(std::string text, bool error, double now) {
    mToasts.push_back({std::move(text), error, now + (error ? 8.0 : 3.5)});
    while (mToasts.size() > 5) mToasts.pop_front();
}

void Toasts::draw(double now, int width, int height) {
    std::erase_if(mToasts, [now](const Toast& t) { return t.until <= now; });
    if (mToasts.empty()) return;
    const float margin = 12.0f;
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(width) - margin, static_cast<float>(height) - margin), ImGuiCond_Always, ImVec2(1.0f, 1.0f));
    ImGui::SetNextWindowBgAlpha(0.8f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoInputs;
    const bool open = ImGui::Begin("##toasts", nullptr, flags);
    // In front of every panel without taking the keyboard's focus (issue #38 defect 6: toasts showed under the
    // material panel).
    ImGui::BringWindowToDisplayFront(ImGui::GetCurrentWindow());
    if (open) {
        ImGui::PushTextWrapPos(std::min(520.0f, static_cast<float>(width) * 0.6f));
        for (const Toast& t : mToasts) {
            const float fade = static_cast<float>(std::clamp(t.until - now, 0.0, 1.0));
            const ImVec4 colour = t.error ? ImVec4(1.0f, 0.45f, 0.4f, fade) : ImVec4(0.75f, 0.95f, 0.75f, fade);
            ImGui::TextColored(colour, "%s", t.text.c_str());
        }
        ImGui::PopTextWrapPos();
    }
    ImGui::End();
}

}  // namespace tessera::ui
