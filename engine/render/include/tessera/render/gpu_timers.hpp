#pragma once
// GL_TIME_ELAPSED per pass without stalling: each pass has a ring of queries, and a result is read only once
// the driver says it is available (a frame or more later). Reading right after glEndQuery would wait for the
// GPU to finish the pass, every pass, every frame.
#include <array>
#include <cstddef>
#include <vector>

#include "tessera/gl/objects.hpp"

namespace tessera::render {

class GpuTimers {
public:
    static constexpr std::size_t kRing = 4;

    // Starts a frame of `passes` timed passes: collects every result that has arrived since.
    void beginFrame(std::size_t passes);
    void begin(std::size_t pass);
    void end(std::size_t pass);
    // The newest finished measurement of the pass (from an earlier frame), -1 before the first one.
    [[nodiscard]] double milliseconds(std::size_t pass) const;

private:
    struct Pass {
        std::array<gl::Query, kRing> queries;
        std::array<bool, kRing> pending{};
        std::array<unsigned, kRing> frame{};  // frame each pending query was issued in
        double latest = -1.0;
        unsigned latestFrame = 0;
    };
    void collect(Pass& pass, std::size_t slot, bool wait);
    std::vector<Pass> mPasses;
    unsigned mFrame = 0;
};

}  // namespace tessera::render
