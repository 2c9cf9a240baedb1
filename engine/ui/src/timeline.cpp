#include "tessera/ui/timeline.hpp"

#include <algorithm>
#include <cmath>

namespace tessera::ui {

std::optional<std::pair<std::size_t, int>> Timeline::draw(Playback& playback, const std::vector<TimelineModel>& models) {
    std::optional<std::pair<std::size_t, int>> chosen;
    if (ImGui::Button(playback.playing ? "Pause" : "Play")) playback.playing = !playback.playing;
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    mPlayCentre = ImVec2((a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f);
    ImGui::SameLine();
    if (ImGui::Button("|<")) playback.time = 0.0;
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
    ImGui::DragFloat("speed", &playback.speed, 0.01f, -4.0f, 4.0f, "%.2fx");
    // Scrubbing runs over the longest animation playing (a minute when none plays: effects and water read the time too).
    float longest = 0.0f;
    for (const TimelineModel& m : models) longest = std::max(longest, m.duration);
    const float end = longest > 0.0f ? longest : 60.0f;
    float shown = longest > 0.0f ? static_cast<float>(std::fmod(std::max(0.0, playback.time), static_cast<double>(end))) : static_cast<float>(playback.time);
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::SliderFloat("##time", &shown, 0.0f, end, "%.3f s")) {
        playback.time = shown;
        playback.playing = false;  // scrubbing holds the frame
    }
    for (std::size_t i = 0; i < models.size(); ++i) {
        const TimelineModel& m = models[i];
        if (m.animations.empty()) continue;
        ImGui::PushID(static_cast<int>(i));
        const std::string current = m.playing >= 0 && static_cast<std::size_t>(m.playing) < m.animations.size() ? m.animations[static_cast<std::size_t>(m.playing)]
                                                                                                                : std::string("(rest pose)");
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12.0f);
        if (ImGui::BeginCombo(m.name.c_str(), current.c_str())) {
            if (ImGui::Selectable("(rest pose)", m.playing < 0)) chosen = {{i, -1}};
            for (std::size_t a = 0; a < m.animations.size(); ++a)
                if (ImGui::Selectable((m.animations[a] + "##" + std::to_string(a)).c_str(), m.playing == static_cast<int>(a))) chosen = {{i, static_cast<int>(a)}};
            ImGui::EndCombo();
        }
        ImGui::PopID();
    }
    return chosen;
}

}  // namespace tessera::ui
