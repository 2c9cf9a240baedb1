#pragma once
// The view of one frame as the caller gives it (size, time, how it is measured, the UI hook) and the timings it
// gets back. Shared by the FrameRenderer and the pass executors it calls, neither of which includes the other.
#include <functional>
#include <string>

#include <glm/glm.hpp>

namespace tessera::render {

enum class TimingMode { Off, Queries, Finish };

struct PassTiming {
    std::string name;
    double cpuMs = 0.0;  // submission time; with TimingMode::Finish, submission plus GPU completion
    double gpuMs = -1.0; // GL_TIME_ELAPSED of this pass in the newest frame whose result has arrived; -1 until then
};

// The view of one frame: its size, time and how it is measured.
struct FrameSettings {
    int width = 640;
    int height = 360;
    float time = 0.0f;
    bool wireframe = false;
    TimingMode timing = TimingMode::Off;
    std::function<void()> ui;  // called for `ui` passes, with the output target bound
};

// The main camera's temporal state for one frame (PipelineDesc::jitterIf): its sub-pixel jitter and last frame.
struct TemporalState {
    glm::vec2 jitter{0.0f};                  // the projection's offset in NDC this frame
    glm::mat4 previousViewProjection{1.0f};  // unjittered, last frame's (this frame's when there was none)
    int historyFrames = 0;                   // frames of history a temporal pass may use (0: start again)
};

// Jittered frames cycle through this many offsets (the Halton (2,3) sequence from index 1). 32: a still view then
// converges within 32 dB of a 16-sample supersampled one; 16 offsets of Halton (2,3) stop at 30.8 dB (temporal_aa_test).
inline constexpr int kJitterSamples = 32;

}  // namespace tessera::render
