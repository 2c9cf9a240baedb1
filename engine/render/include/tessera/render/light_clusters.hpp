#pragma once
// Clustered lighting (issue #17): the scene's lights in one storage buffer (binding 5) and, each frame, a
// compute pass (shaders/engine/cluster_lights.comp) that splits the camera's view into a grid of clusters
// (tiles x exponential depth slices, the pipeline's `lighting.clusters`) and lists, per cluster, the point and
// spot lights whose range reaches it (binding 6). Lit effects loop over their cluster's list and the directional
// lights (shaders/include/tessera/lights.glsl). A cluster holds at most `capacity` lights: more is counted
// (stats().overflowing) and warned about once by the renderer, never written past the list.
//
// The reference method (the seed's loop over every light) reads the same light buffer and skips the pass.
#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/core/diagnostic.hpp"
#include "tessera/gl/objects.hpp"
#include "tessera/gl/render_state.hpp"
#include "tessera/render/blocks.hpp"

namespace tessera::effect {
class Library;
class Material;
}  // namespace tessera::effect

namespace tessera::render {

inline constexpr int kLightBufferBinding = 5;
inline constexpr int kClusterBufferBinding = 6;
inline constexpr int kClusterStatsBinding = 7;

// What the assignment found in one frame (read back a few frames later, without a stall, or at once with wait).
struct ClusterStats {
    bool valid = false;      // false until a frame's counters came back
    int clusters = 0;
    int lights = 0;          // lights in the buffer (directional ones are not listed)
    int listed = 0;          // light indices written, over all clusters
    int maxInCluster = 0;    // the most lights that reached one cluster (before the capacity cut)
    int overflowing = 0;     // clusters that lost lights to the capacity
    int capacity = 0;
};

class LightClusters {
public:
    // The grid and capacity (pipeline `lighting`); the assignment program is built from the engine's effects
    // (without them, ready() is false and problems() says why).
    [[nodiscard]] Diagnostics prepare(effect::Library& library, gl::StateTracker& state, glm::ivec3 grid, int capacity);
    // The lights as the shaders read them (every light of the scene, in scene order); writes only the span that
    // changed since the last call.
    void upload(const std::vector<LightData>& lights);
    [[nodiscard]] std::size_t bytesUploaded() const { return mUploadedBytes; }  // by the last upload()
    // Fills the block's cluster fields for the camera (`view`, `projection`, its near and far planes).
    void describe(LightsBlock& block, const glm::mat4& view, const glm::mat4& projection, float nearPlane, float farPlane) const;
    // Lists each cluster's lights on the GPU. The lights block filled by describe() must be bound (the pass reads it).
    void assign();
    // Binds the light list and cluster buffers for lit draws.
    void bind(gl::StateTracker& state) const;
    // The latest counters that came back; with `wait`, this frame's (a stall: tools and tests).
    [[nodiscard]] ClusterStats stats(bool wait);
    [[nodiscard]] glm::ivec3 grid() const { return mGrid; }
    [[nodiscard]] int capacity() const { return mCapacity; }
    [[nodiscard]] bool ready() const { return mAssign != nullptr; }
    // Why the assignment program is missing (when !ready()).
    [[nodiscard]] const Diagnostics& problems() const { return mProblems; }

private:
    void collect(std::size_t slot, bool wait);
    gl::StateTracker* mState = nullptr;
    effect::Material* mAssign = nullptr;
    Diagnostics mProblems;
    glm::ivec3 mGrid{32, 18, 48};
    int mCapacity = 128;
    gl::Buffer mLights;
    std::size_t mLightCapacity = 0;
    std::size_t mLightCount = 0;
    std::vector<LightData> mUploaded;  // what the buffer holds
    std::size_t mUploadedBytes = 0;
    gl::Buffer mClusters;
    // Counters: one small buffer per frame in flight, each read once its fence has passed.
    std::array<gl::Buffer, 3> mCounters;
    std::array<gl::Fence, 3> mCounterFences;
    std::array<bool, 3> mCounterPending{};
    std::array<int, 3> mCounterLights{};
    int mCounterSlot = 0;
    ClusterStats mLatest;
};

}  // namespace tessera::render
