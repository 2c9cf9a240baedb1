#pragma once
// Frame times over the last few seconds as a graph, and the pipeline's passes with their CPU and GPU times.
#include <array>
#include <vector>

#include "tessera/render/renderer.hpp"

namespace tessera::ui {

class FrameStats {
public:
    void addFrame(double milliseconds);
    // Graph plus one row per pass (GPU time when the frame ran with TimingMode::Queries).
    void draw(const std::vector<render::PassTiming>& timings) const;

private:
    static constexpr std::size_t kFrames = 240;
    std::array<float, kFrames> mMilliseconds{};
    std::size_t mNext = 0;
    std::size_t mCount = 0;
};

}  // namespace tessera::ui
