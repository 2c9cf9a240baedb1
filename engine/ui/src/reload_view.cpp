#include "tessera/ui/reload_view.hpp"

#include <imgui.h>

namespace tessera::ui {

namespace {
const ImVec4 kError{1.0f, 0.45f, 0.4f, 1.0f};
const ImVec4 kWarning{1.0f, 0.8f, 0.35f, 1.0f};
const ImVec4 kGood{0.55f, 0.9f, 0.55f, 1.0f};
}  // namespace

void drawReloadStatus(const render::HotReloader& reloader) {
    if (reloader.problems().empty()) {
        ImGui::TextColored(kGood, "all files load; edits to data/ and shaders/ apply on save");
    } else {
        ImGui::TextColored(kError, "%zu thing(s) failed to rebuild; the last good version keeps drawing", reloader.problems().size());
        for (const auto& [what, diagnostics] : reloader.problems()) {
            ImGui::Separator();
            ImGui::TextUnformatted(what.c_str());
            for (const Diagnostic& d : diagnostics.items()) {
                const ImVec4 colour = d.severity == Severity::Error ? kError : kWarning;
                ImGui::PushStyleColor(ImGuiCol_Text, colour);
                ImGui::TextWrapped("%s", d.str().c_str());
                ImGui::PopStyleColor();
            }
        }
    }
    if (reloader.history().empty()) return;
    ImGui::Separator();
    ImGui::TextDisabled("recent rebuilds");
    const auto& history = reloader.history();
    for (std::size_t i = history.size(); i-- > 0 && history.size() - i <= 8;) {
        const render::ReloadRecord& r = history[i];
        ImGui::TextColored(r.ok ? kGood : kError, "%s %6.1f ms  %s", r.ok ? "ok  " : "fail", r.milliseconds, r.what.c_str());
    }
}

}  // namespace tessera::ui
