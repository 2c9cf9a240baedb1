// The timeline panel (ui/timeline.hpp): the scene clock advances while playing at its speed, holds when paused,
// and the play/pause button driven through ImGui's input toggles it.
#if TESSERA_HAVE_UI
#include <gtest/gtest.h>

#include "imgui_frames.hpp"
#include "tessera/ui/timeline.hpp"

namespace tessera::testing {
namespace {

TEST(Timeline, TheClockFollowsPlaySpeedAndPause) {
    ui::Playback p;
    p.advance(0.5);
    EXPECT_DOUBLE_EQ(p.time, 0.5);
    p.speed = -2.0f;
    p.advance(0.1);
    EXPECT_DOUBLE_EQ(p.time, 0.3);
    p.playing = false;
    p.advance(1.0);
    EXPECT_DOUBLE_EQ(p.time, 0.3) << "paused: held";
}

TEST(Timeline, ThePlayButtonPausesAndPlays) {
    ImGuiFrames frames;
    ui::Timeline timeline;
    ui::Playback playback;
    const std::vector<ui::TimelineModel> models{{"walker", {"walk", "wave"}, 0, 2.0f}};
    auto frame = [&](const glm::vec2& mouse, bool down) {
        frames.frame(mouse, down, [&] {
            ImGui::SetNextWindowPos(ImVec2(100, 100));
            ImGui::Begin("Timeline");
            const auto chosen = timeline.draw(playback, models);
            EXPECT_FALSE(chosen) << "no animation chosen without a click on the list";
            ImGui::End();
        });
    };
    frame({0, 0}, false);
    frame({0, 0}, false);
    const ImVec2 at = timeline.playButtonCentre();
    ASSERT_GT(at.x, 100.0f);
    EXPECT_TRUE(playback.playing);
    frame({at.x, at.y}, false);
    frame({at.x, at.y}, true);
    frame({at.x, at.y}, false);
    EXPECT_FALSE(playback.playing) << "Pause clicked";
    frame({at.x, at.y}, true);
    frame({at.x, at.y}, false);
    EXPECT_TRUE(playback.playing) << "Play clicked";
}

}  // namespace
}  // namespace tessera::testing
#endif
