#include "tessera/render/light_clusters.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "tessera/effect/library.hpp"
#include "tessera/effect/material.hpp"

namespace tessera::render {

namespace {
constexpr const char* kAssignEffect = "data/effects/engine/cluster_lights.effect.yaml";
constexpr int kGroupSize = 64;  // shaders/engine/cluster_lights.comp local_size_x
struct Counters {
    GLuint listed, most, overflowing, unused;
};
}  // namespace

Diagnostics LightClusters::prepare(effect::Library& library, gl::StateTracker& state, glm::ivec3 grid, int capacity) {
    Diagnostics d;
    mState = &state;
    mGrid = grid;
    mCapacity = capacity;
    const std::size_t clusters = static_cast<std::size_t>(grid.x) * static_cast<std::size_t>(grid.y) * static_cast<std::size_t>(grid.z);
    // Counts, then `capacity` indices per cluster; all zero until the first assignment.
    const std::vector<GLuint> zero(clusters * (1 + static_cast<std::size_t>(capacity)), 0u);
    mClusters = gl::Buffer("light clusters", zero.size() * sizeof(GLuint), zero.data());
    for (std::size_t i = 0; i < mCounters.size(); ++i) {
        mCounters[i] = gl::Buffer("light cluster counters " + std::to_string(i), sizeof(Counters));
        mCounterPending[i] = false;
    }
    mLatest = {};
    upload({});
    // A project root without the engine's effects (as some tests make) renders with the reference loop.
    auto material = library.passMaterial("engine#cluster_lights", kAssignEffect, {});
    if (!material) {
        mProblems = material.diagnostics();
        return d;
    }
    if (!(*material)->drawProgram(describe::PassKind::Compute)) {
        mProblems.error(SourcePos{kAssignEffect}, "the light assignment program did not build");
        return d;
    }
    mAssign = *material;
    return d;
}

void LightClusters::upload(const std::vector<LightData>& lights) {
    mLightCount = lights.size();
    if (lights.size() > mLightCapacity || !mLights) {
        mLightCapacity = std::max<std::size_t>({lights.size(), 16, mLightCapacity * 2});
        mLights = gl::Buffer("lights", mLightCapacity * sizeof(LightData));
        mUploaded.clear();
    }
    // Only the span of lights that changed since the last upload (a moved light, a shadow map's new matrix).
    std::size_t first = 0, last = lights.size();
    if (mUploaded.size() == lights.size()) {
        while (first < last && std::memcmp(&lights[first], &mUploaded[first], sizeof(LightData)) == 0) ++first;
        while (last > first && std::memcmp(&lights[last - 1], &mUploaded[last - 1], sizeof(LightData)) == 0) --last;
    }
    mUploadedBytes = (last - first) * sizeof(LightData);
    if (last > first) mLights.update(first * sizeof(LightData), mUploadedBytes, &lights[first]);
    mUploaded = lights;
}

void LightClusters::describe(LightsBlock& block, const glm::mat4& view, const glm::mat4& projection, float nearPlane, float farPlane) const {
    const int clusters = mGrid.x * mGrid.y * mGrid.z;
    block.count.w = mCapacity;
    block.clusterGrid = glm::ivec4(mGrid, clusters);
    // An infinite far plane (glTF cameras may have one): slices out to 10^5 near planes, the last one beyond.
    const float n = std::isfinite(nearPlane) ? std::max(nearPlane, 1e-4f) : 0.1f;
    const float f = std::isfinite(farPlane) ? std::min(std::max(farPlane, n * 1.001f), n * 1e5f) : n * 1e5f;
    block.clusterDepth = {n, f, static_cast<float>(mGrid.z) / std::log(f / n), 0.0f};
    block.clusterView = view;
    block.clusterProjection = projection;
    block.clusterInverseProjection = glm::inverse(projection);
}

void LightClusters::assign() {
    if (!mAssign || !mState) return;
    gl::StateTracker& state = *mState;
    const std::size_t slot = static_cast<std::size_t>(mCounterSlot);
    mCounterSlot = (mCounterSlot + 1) % static_cast<int>(mCounters.size());
    if (mCounterPending[slot]) collect(slot, true);  // three frames old: long done
    const Counters zero{};
    mCounters[slot].update(0, sizeof zero, &zero);
    const effect::CompiledProgram* program = mAssign->drawProgram(describe::PassKind::Compute);
    state.useProgram(program->program.id());
    mAssign->bind(state);
    state.bindStorageBuffer(kLightBufferBinding, mLights.id());
    state.bindStorageBuffer(kClusterBufferBinding, mClusters.id());
    state.bindStorageBuffer(kClusterStatsBinding, mCounters[slot].id());
    const int clusters = mGrid.x * mGrid.y * mGrid.z;
    state.dispatch(static_cast<GLuint>((clusters + kGroupSize - 1) / kGroupSize), 1, 1);
    state.memoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    mCounterFences[slot].place();
    mCounterPending[slot] = true;
    mCounterLights[slot] = static_cast<int>(mLightCount);
    // Older frames' counters that have come back in the meantime.
    for (std::size_t i = 0; i < mCounters.size(); ++i)
        if (i != slot && mCounterPending[i] && mCounterFences[i].signalled()) collect(i, false);
}

void LightClusters::collect(std::size_t slot, bool wait) {
    if (wait) mCounterFences[slot].wait();
    Counters c{};
    mCounters[slot].read(0, sizeof c, &c);
    mCounterPending[slot] = false;
    ClusterStats s;
    s.valid = true;
    s.clusters = mGrid.x * mGrid.y * mGrid.z;
    s.lights = mCounterLights[slot];
    s.listed = static_cast<int>(c.listed);
    s.maxInCluster = static_cast<int>(c.most);
    s.overflowing = static_cast<int>(c.overflowing);
    s.capacity = mCapacity;
    mLatest = s;
}

void LightClusters::bind(gl::StateTracker& state) const {
    state.bindStorageBuffer(kLightBufferBinding, mLights.id());
    state.bindStorageBuffer(kClusterBufferBinding, mClusters.id());
}

ClusterStats LightClusters::stats(bool wait) {
    if (wait) {
        // The newest pending frame is the last assignment.
        const std::size_t newest = static_cast<std::size_t>((mCounterSlot + static_cast<int>(mCounters.size()) - 1) % static_cast<int>(mCounters.size()));
        if (mCounterPending[newest]) collect(newest, true);
    }
    return mLatest;
}

}  // namespace tessera::render
