#include "tessera/ui/frame_stats.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace tessera::ui {

void FrameStats::addFrame(double milliseconds) {
    mMilliseconds[mNext] = static_cast<float>(milliseconds);
    mNext = (mNext + 1) % kFrames;
    mCount = std::min(mCount + 1, kFrames);
}

void FrameStats::draw(const std::vector<render::PassTiming>& timings) const {
    float average = 0.0f, worst = 0.0f;
    for (std::size_t i = 0; i < mCount; ++i) {
        average += mMilliseconds[i] / static_cast<float>(std::max<std::size_t>(1, mCount));
        worst = std::max(worst, mMilliseconds[i]);
    }
    char overlay[64];
    std::snprintf(overlay, sizeof overlay, "avg %.1f ms (%.1f fps), max %.1f", average, average > 0.0f ? 1000.0f / average : 0.0f, worst);
    // Oldest first: the ring buffer starts at mNext once it is full.
    const int offset = mCount == kFrames ? static_cast<int>(mNext) : 0;
    ImGui::PlotLines("##frames", mMilliseconds.data(), static_cast<int>(mCount), offset, overlay, 0.0f, std::max(16.7f, worst * 1.1f),
                     ImVec2(ImGui::GetContentRegionAvail().x, 64.0f));
    if (!ImGui::BeginTable("passes", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) return;
    ImGui::TableSetupColumn("pass");
    ImGui::TableSetupColumn("cpu ms");
    ImGui::TableSetupColumn("gpu ms");
    ImGui::TableHeadersRow();
    for (const render::PassTiming& t : timings) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(t.name.c_str());
        ImGui::TableNextColumn();
        ImGui::Text("%.2f", t.cpuMs);
        ImGui::TableNextColumn();
        if (t.gpuMs >= 0.0) ImGui::Text("%.2f", t.gpuMs);
        else ImGui::TextDisabled("-");
    }
    ImGui::EndTable();
}

}  // namespace tessera::ui
