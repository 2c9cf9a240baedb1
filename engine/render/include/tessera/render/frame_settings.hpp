#pragma once
// The view of one frame as the caller gives it (size, time, how it is measured, the UI hook) and the timings it
// gets back. Shared by the FrameRenderer and the pass executors it calls, neither of which includes the other.
#include <functional>
#include <string>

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

}  // namespace tessera::render
