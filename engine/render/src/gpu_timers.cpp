#include "tessera/render/gpu_timers.hpp"

namespace tessera::render {

void GpuTimers::collect(Pass& pass, std::size_t slot, bool wait) {
    if (!pass.pending[slot] || (!wait && !pass.queries[slot].available())) return;
    const double ms = static_cast<double>(pass.queries[slot].result()) / 1e6;
    pass.pending[slot] = false;
    if (pass.frame[slot] >= pass.latestFrame) {
        pass.latest = ms;
        pass.latestFrame = pass.frame[slot];
    }
}

void GpuTimers::beginFrame(std::size_t passes) {
    if (mPasses.size() != passes) {
        mPasses.clear();
        mPasses.resize(passes);
        for (Pass& p : mPasses)
            for (gl::Query& q : p.queries) q = gl::Query("pass timer", GL_TIME_ELAPSED);
    }
    ++mFrame;
    for (Pass& p : mPasses)
        for (std::size_t slot = 0; slot < kRing; ++slot) collect(p, slot, false);
}

void GpuTimers::begin(std::size_t pass) {
    Pass& p = mPasses[pass];
    const std::size_t slot = mFrame % kRing;
    collect(p, slot, true);  // kRing frames old: normally long available
    p.queries[slot].begin();
}

void GpuTimers::end(std::size_t pass) {
    Pass& p = mPasses[pass];
    const std::size_t slot = mFrame % kRing;
    p.queries[slot].end();
    p.pending[slot] = true;
    p.frame[slot] = mFrame;
}

double GpuTimers::milliseconds(std::size_t pass) const { return pass < mPasses.size() ? mPasses[pass].latest : -1.0; }

}  // namespace tessera::render
