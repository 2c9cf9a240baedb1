#pragma once
// The timeline panel: the scene clock the game draws with (play, pause, speed, scrubbing) and, per model that has
// animations, which one plays. Scene time drives everything animated (models, effects that read the time, water).
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <imgui.h>

namespace tessera::ui {

struct Playback {
    double time = 0.0;  // scene seconds
    bool playing = true;
    float speed = 1.0f;
    void advance(double seconds) {
        if (playing) time += seconds * speed;
    }
};

// One model instance as the panel shows it.
struct TimelineModel {
    std::string name;                     // the scene object that places it
    std::vector<std::string> animations;  // the file's animations
    int playing = -1;                     // the one playing (-1: the rest pose; blends show their first)
    float duration = 0.0f;                // of the one playing
};

class Timeline {
public:
    // Draws the panel's contents into the current window. Returns a model whose animation was chosen this frame
    // and the choice (-1: the rest pose).
    std::optional<std::pair<std::size_t, int>> draw(Playback& playback, const std::vector<TimelineModel>& models);
    // Where the play/pause button was drawn in the last frame (screen pixels): tests click it.
    [[nodiscard]] ImVec2 playButtonCentre() const { return mPlayCentre; }

private:
    ImVec2 mPlayCentre{};
};

}  // namespace tessera::ui
