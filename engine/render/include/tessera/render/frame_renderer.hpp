#pragma once
// Draws a RenderScene with a pipeline: the lights of the frame, the shadow passes, the scene passes, post stages,
// copies and the UI hook, each run by a small pass executor (src/frame_passes.hpp) that gets what it draws with as
// data. Owns what belongs to the pipeline rather than to the scene: render targets, post materials, the light
// clusters, the frame's blocks, timers and counters, quality presets and picking. Everything it draws comes from the
// effect library; it names no shader.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "tessera/asset/image_data.hpp"
#include "tessera/core/log.hpp"
#include "tessera/core/result.hpp"
#include "tessera/describe/pipeline_desc.hpp"
#include "tessera/effect/library.hpp"
#include "tessera/gl/render_state.hpp"
#include "tessera/render/blocks.hpp"
#include "tessera/render/engine_textures.hpp"
#include "tessera/render/frame_settings.hpp"
#include "tessera/render/gpu_timers.hpp"
#include "tessera/render/light_clusters.hpp"
#include "tessera/render/render_targets.hpp"
#include "tessera/render/render_world.hpp"
#include "tessera/render/scene_drawer.hpp"
#include "tessera/render/shadow_maps.hpp"

namespace tessera::render {

class RenderScene;

// How the last frame lit: the lights, the method, what the cluster assignment found, the shadow budget's use.
struct LightReport {
    int lights = 0;
    int directional = 0;
    bool clustered = false;
    glm::ivec3 grid{0};
    ClusterStats clusters;   // valid only for clustered lighting
    int shadowed = 0;        // point and spot lights with a map this frame
    int overBudget = 0;      // point and spot lights that want one but have none (beyond the budget or out of view)
    int budget = 0;
    std::size_t bytesUploaded = 0;  // of the light buffer this frame (only what changed)
    [[nodiscard]] std::string str() const;  // one line for render --stats, bench and the game
};

class FrameRenderer {
public:
    // The pipeline's post materials and GPU resources; `state` is the tracker of the context it draws in.
    static Result<std::unique_ptr<FrameRenderer>> create(effect::Library& library, gl::StateTracker& state, describe::PipelineDesc pipeline,
                                                         const Logger& logger);
    ~FrameRenderer();
    FrameRenderer(const FrameRenderer&) = delete;
    FrameRenderer& operator=(const FrameRenderer&) = delete;

    // One frame of `scene` (posed at settings.time) through every pass of the pipeline.
    void render(RenderScene& scene, const FrameSettings& settings);

    // The pipeline's output target as 8-bit RGBA, top row first.
    [[nodiscard]] asset::ImageData readOutput();
    [[nodiscard]] const gl::Texture* outputTexture();
    // A target's colour as floats (RGBA, top row first), e.g. the unclamped HDR scene; empty when unknown.
    [[nodiscard]] std::vector<float> readTargetFloat(const std::string& target, int& width, int& height);
    [[nodiscard]] const RenderTargets& targets() const { return mTargets; }
    [[nodiscard]] RenderTarget* findTarget(const std::string& name) { return mTargets.find(name); }
    [[nodiscard]] gl::StateTracker& state() { return mState; }

    // The pipeline as it is now (switches and presets applied).
    [[nodiscard]] const describe::PipelineDesc& pipeline() const { return mPipeline; }
    // A pipeline switch (`switches:`) on or off, as the file's `NAME: true|false` would say.
    void setSwitch(const std::string& name, bool on) { mPipeline.setSwitch(name, on); }
    // The pipeline's depth_prepass, lod_pixel_error and post form (compute or fragment) over the file's or the
    // measured default (benchmarks).
    void setDepthPrepass(bool on) { mPipeline.depthPrepass = on; }
    void setLodPixelError(float pixels) { mPipeline.lodPixelError = pixels; }
    void setComputePost(bool compute) {
        mPipeline.computeByDefault = compute;
        mPipeline.postFormAuto = false;
    }
    // Per pipeline pass, its post material (nullptr for other passes): the library's, whose values panels edit.
    [[nodiscard]] const std::vector<effect::Material*>& postMaterials() const { return mPostMaterials; }
    // Parameter `parameter` of the post pass named `pass`; false when there is no such pass or value.
    bool setPostValue(const std::string& pass, const std::string& parameter, const std::vector<float>& values);

    // A quality preset of the pipeline (`quality:`): "high" is the files as they say; another name applies that
    // preset's switches and effect values over them (to every material of the effect `scene` draws with and the
    // post passes), after putting back what an earlier preset changed. An unknown name is an error and changes
    // nothing; a value an effect does not take is a warning.
    [[nodiscard]] Diagnostics setQuality(const RenderScene& scene, const std::string& name);
    [[nodiscard]] const std::string& quality() const { return mQuality; }

    // Picking (editors): which scene object covers pixel (x, y) of the last frame's output (top-left origin).
    // requestPick draws the objects the pixel's ray meets (by their world bounds) with their depth-only
    // variants into a depth target scissored to that pixel, then each again where the depth is equal inside an
    // occlusion query; pickResult() reads the queries once the GPU has answered (nullopt until then, or when
    // nothing was asked; `wait`: now, a stall for tools and tests). -1: no object there. Objects whose effect
    // has no depth-only variant are not picked.
    void requestPick(RenderScene& scene, int x, int y);
    [[nodiscard]] std::optional<int> pickResult(bool wait = false);
    [[nodiscard]] int pickCandidates() const { return mPickCandidates; }

    [[nodiscard]] const std::vector<PassTiming>& timings() const { return mTimings; }
    // Per pass of the last frame: objects wanted, culled, drawn and draw calls (shadow views summed per light).
    [[nodiscard]] const std::vector<PassCounters>& counters() const { return mCounters; }
    // The same with the GPU culling pass's counts read back from `scene`'s world (a stall: tools and tests).
    [[nodiscard]] const std::vector<PassCounters>& resolvedCounters(const RenderScene& scene);

    // Clustered lighting (the pipeline's `lighting`); clusteredLighting() false: the seed's reference loop.
    [[nodiscard]] const LightClusters& lightClusters() const { return mClusters; }
    [[nodiscard]] bool clusteredLighting() const { return mClustered; }
    void setClusteredLighting(bool on) { mClustered = on && mClusters.ready(); }
    // Another cluster grid or capacity (bench, experiments); false when the assignment program is missing.
    bool setClusterGrid(glm::ivec3 grid, int capacity);
    // The last frame's lighting of `scene`; `wait` reads this frame's cluster counters (a stall: tools and tests).
    [[nodiscard]] LightReport lightReport(const RenderScene& scene, bool wait);

private:
    FrameRenderer(effect::Library& library, gl::StateTracker& state, const Logger& logger);
    Diagnostics build(describe::PipelineDesc pipeline);
    // The light buffer and block for this frame; `assign` also lists each cluster's lights (clustered lighting).
    void uploadLights(RenderScene& scene, const FrameSettings& settings, bool assign);
    void bindCameraValues(const describe::Camera& camera);
    void runShadowPasses(RenderScene& scene, const FrameSettings& settings);
    // This frame's jitter and history (PipelineDesc::jitterIf) from the last frame's.
    void updateTemporal(const describe::Camera& camera, const FrameSettings& settings);
    // The opaque scene's depth that later passes read (nullptr: none yet this frame, the far plane instead).
    void setSceneDepth(const gl::Texture* depth);
    void setSceneColor(const gl::Texture* color);

    effect::Library& mLibrary;
    const Logger& mLogger;
    gl::StateTracker& mState;
    describe::PipelineDesc mPipeline;
    std::vector<effect::Material*> mPostMaterials;  // per pipeline pass (nullptr for non-post passes)
    RenderTargets mTargets;
    SceneDrawer mDrawer{mState};
    gl::Buffer mLightsBuffer;
    LightClusters mClusters;
    std::vector<LightData> mLightData;
    bool mClustered = false;
    bool mWarnedOverflow = false;
    std::size_t mLightBytes = 0;
    ShadowStats mShadowStats;
    std::vector<PassCounters> mCounters;
    std::vector<PassTiming> mTimings;
    GpuTimers mTimers;
    EngineTextures mEngineTextures;  // what draws bind besides their materials (the scene depth: the last copy pass's this frame)
    gl::VertexArray mEmptyVertexArray;
    gl::Texture mFarDepth;  // 1x1 depth at the far plane, when no copy pass ran
    gl::Texture mNoSceneColor;  // 1x1 black, when no colour copy pass ran
    std::map<std::size_t, GbufferFramebuffer> mGbufferFramebuffers;  // per scene pass with a G-buffer
    std::set<std::string> mGbufferDrawn;  // G-buffer targets written this frame
    std::set<std::string> mPassInputs;    // targets some pass reads as an input
    std::set<const effect::Material*> mReported;  // on-demand variants (motion) that failed to build, said once
    float mFrameTime = 0.0f;
    // Temporal anti-aliasing: this frame's state and what the last frame was.
    TemporalState mTemporal;
    struct {
        glm::mat4 viewProjection{1.0f};
        int width = 0, height = 0;
        bool jittered = false;
    } mTemporalLast;
    int mJitterIndex = 0;
    glm::mat4 mTemporalViewProjection{1.0f};  // this frame's camera, unjittered
    // Quality presets: what the current one changed, as it was.
    std::string mQuality = "high";
    std::vector<std::pair<std::string, bool>> mQualitySwitches;
    std::vector<std::pair<std::string, int>> mQualitySamples;
    std::optional<float> mQualityLod;  // the pipeline's lod_pixel_error before the preset changed it
    std::vector<std::tuple<effect::Material*, std::string, std::vector<float>>> mQualityValues;
    // Picking.
    struct PickQuery {
        int object = -1;
        gl::Query query;
    };
    std::vector<PickQuery> mPickQueries;
    std::optional<int> mPicked;  // answered, not yet taken
    gl::Texture mPickDepth;
    gl::Framebuffer mPickFramebuffer;
    int mPickCandidates = 0;
};

}  // namespace tessera::render
