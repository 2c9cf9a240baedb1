#pragma once
// Runs a pipeline over a scene: shadow maps, scene queues, post stages, UI hook. Everything it draws comes
// from the effect library; the renderer itself names no shader.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include "tessera/asset/image_data.hpp"
#include "tessera/core/log.hpp"
#include "tessera/effect/library.hpp"
#include "tessera/gl/render_state.hpp"
#include "tessera/render/environment.hpp"
#include "tessera/render/blocks.hpp"
#include "tessera/render/gpu_mesh.hpp"
#include "tessera/render/gpu_timers.hpp"
#include "tessera/render/light_clusters.hpp"
#include "tessera/describe/pipeline_desc.hpp"
#include "tessera/render/render_object.hpp"
#include "tessera/render/render_targets.hpp"
#include "tessera/render/render_world.hpp"
#include "tessera/render/scene_drawer.hpp"
#include "tessera/render/shadow_maps.hpp"
#include "tessera/describe/scene_desc.hpp"

namespace tessera::render {

// A scene object that places a whole model: its node tree (posed each frame when animated) places its
// render objects and lights, under the object's own transform.
struct ModelInstance {
    std::size_t object = 0;                      // index into the scene's objects
    std::shared_ptr<const asset::ModelData> data;
    std::vector<asset::ModelNode> pose;          // node locals now
    int animation = -1;                          // into data->animations; -1 holds the rest pose
    std::vector<std::pair<std::size_t, int>> lights;  // (index into the scene's lights, model light)
};

enum class TimingMode { Off, Queries, Finish };

struct PassTiming {
    std::string name;
    double cpuMs = 0.0;  // submission time; with TimingMode::Finish, submission plus GPU completion
    double gpuMs = -1.0; // GL_TIME_ELAPSED of this pass in the newest frame whose result has arrived; -1 until then
};

struct FrameSettings {
    int width = 640;
    int height = 360;
    float time = 0.0f;
    bool wireframe = false;
    TimingMode timing = TimingMode::Off;
    std::function<void()> ui;  // called for `ui` passes, with the output target bound
};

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

class Renderer {
public:
    // Loads the scene file, its pipeline, every material and mesh. All problems of all files come back at once.
    // `pipelineOverride` replaces the scene's pipeline file (benchmarks compare pipelines on one scene).
    // `state` is the tracker of the context it draws in (one per context, owned by whoever made the context).
    // `scenePath` may name a model file (.gltf, .glb, ...), which is then viewed with its camera `camera` (-1:
    // its first, or one framing it), the default sky and sun, and the forward pipeline.
    static Result<std::unique_ptr<Renderer>> create(effect::Library& library, gl::StateTracker& state, const std::string& scenePath, const Logger& logger,
                                                    const std::string& pipelineOverride = {}, int camera = -1);
    ~Renderer();

    void render(const FrameSettings& settings);
    // The pipeline's output target as 8-bit RGBA, top row first.
    [[nodiscard]] asset::ImageData readOutput();
    [[nodiscard]] const gl::Texture* outputTexture();
    // A target's colour as floats (RGBA, top row first), e.g. the unclamped HDR scene; empty when unknown.
    [[nodiscard]] std::vector<float> readTargetFloat(const std::string& target, int& width, int& height);
    [[nodiscard]] RenderTargets& targets() { return mTargets; }

    // What the scene says now, edits included (for saving and for panels). Changed only through the edit API below,
    // each of which keeps the render objects, the render world, the shadow layout and the environment in step.
    [[nodiscard]] const describe::SceneDesc& scene() const { return mScene; }
    [[nodiscard]] const describe::PipelineDesc& pipeline() const { return mPipeline; }
    // The pipeline's own settings switched by tools (bench, tests); editors and the game use setSwitch.
    [[nodiscard]] describe::PipelineDesc& pipeline() { return mPipeline; }
    // A pipeline switch (`switches:`) on or off, as the file's `NAME: true|false` would say.
    void setSwitch(const std::string& name, bool on) { mPipeline.setSwitch(name, on); }
    [[nodiscard]] const std::vector<RenderObject>& objects() const { return mObjects; }
    [[nodiscard]] std::vector<RenderObject>& objects() { return mObjects; }
    // Edits (editors, tools, tests): scene object `object` moved, renamed, or casting shadows or not; the camera; the
    // environment and ambient light (the environment is rebuilt in the next frame when what it is made of changed).
    // Out-of-range indices change nothing.
    void setTransform(std::size_t object, const describe::Transform& transform);
    void setObjectName(std::size_t object, const std::string& name);
    void setCastShadows(std::size_t object, bool casts);
    void setCamera(const describe::Camera& camera) { mScene.camera = camera; }
    void setEnvironment(const describe::Environment& environment, const glm::vec3& ambient);
    // Editors: an object put into the scene at `index` (at most the object count), built as a load builds it
    // (mesh, material, a model with its lights); with errors nothing of it stays. removeObject takes one out
    // with what it placed. Either rebuilds the render world's buffers.
    [[nodiscard]] Diagnostics insertObject(std::size_t index, describe::Object object);
    void removeObject(std::size_t index);
    // Picking (editors): which scene object covers pixel (x, y) of the last frame's output (top-left origin).
    // requestPick draws the objects the pixel's ray meets (by their world bounds) with their depth-only
    // variants into a depth target scissored to that pixel, then each again where the depth is equal inside an
    // occlusion query; pickResult() reads the queries once the GPU has answered (nullopt until then, or when
    // nothing was asked; `wait`: now, a stall for tools and tests). -1: no object there. Objects whose effect
    // has no depth-only variant are not picked.
    void requestPick(int x, int y);
    [[nodiscard]] std::optional<int> pickResult(bool wait = false);
    [[nodiscard]] int pickCandidates() const { return mPickCandidates; }
    // Editors: the debug views (debugViewBit flags) over scene object `object`, replacing those it had; its
    // tessellated meshes get none. The views go with the object (removeObject).
    [[nodiscard]] Diagnostics setDebugViews(std::size_t object, unsigned views);
    [[nodiscard]] unsigned debugViews(std::size_t object) const;
    // Editors: scene object `object` hidden (not drawn anywhere, casting nothing) or shown again.
    void setHidden(std::size_t object, bool hidden);
    [[nodiscard]] bool hidden(std::size_t object) const;
    // A quality preset of the pipeline (`quality:`): "high" is the files as they say; another name applies that
    // preset's switches and effect values over them (to every material of the effect the scene draws with), after
    // putting back what an earlier preset changed. An unknown name is an error and changes nothing; a value an
    // effect does not take is a warning.
    [[nodiscard]] Diagnostics setQuality(const std::string& name);
    [[nodiscard]] const std::string& quality() const { return mQuality; }
    // Editors: light `index` replaced by `light`; the shadow maps are laid out again when the change needs it
    // (shadowLayoutChanged: shadows switched, another kind of map - a spot's cone across kMaxSpot2DAngle -, size or
    // cascade count). The only way an editor changes a light.
    void setLight(std::size_t index, const describe::Light& light);
    // Editors: a light put into the scene's lights at `index`, or taken out (shadow maps laid out again).
    void insertLight(std::size_t index, describe::Light light);
    void removeLight(std::size_t index);
    [[nodiscard]] const std::vector<ModelInstance>& models() const { return mModels; }
    // Files whose change means a rebuild of the scene: the scene, its pipeline, the environment image, model
    // files and their buffers (resolved; hot reload compares them).
    [[nodiscard]] const std::vector<std::string>& sceneFiles() const { return mSceneFiles; }
    [[nodiscard]] const std::vector<PassTiming>& timings() const { return mTimings; }
    [[nodiscard]] ShadowMaps& shadows() { return *mShadows; }
    [[nodiscard]] const ShadowMaps& shadows() const { return *mShadows; }
    [[nodiscard]] EnvironmentLighting& environment() { return mEnvironment; }
    [[nodiscard]] gl::StateTracker& state() { return mState; }
    // Per pipeline pass, its post material (nullptr for other passes): their values are edited on the material.
    [[nodiscard]] const std::vector<effect::Material*>& postMaterials() const { return mPostMaterials; }

    [[nodiscard]] RenderWorld& world() { return mWorld; }
    [[nodiscard]] const RenderWorld& world() const { return mWorld; }
    // The last frame's counters with the GPU culling pass's counts read back (a stall: tools and tests).
    [[nodiscard]] const std::vector<PassCounters>& resolvedCounters() {
        mWorld.resolveGpuCounters(mCounters);
        return mCounters;
    }
    // Per pass of the last frame: objects wanted, culled, drawn and draw calls (shadow views summed per light).
    [[nodiscard]] const std::vector<PassCounters>& counters() const { return mCounters; }
    [[nodiscard]] std::vector<PassCounters>& counters() { return mCounters; }
    // Draws the scene's objects for the passes and the shadow maps.
    [[nodiscard]] SceneDrawer& drawer() { return mDrawer; }
    // Clustered lighting (the pipeline's `lighting`); clustered() false: the seed's reference loop.
    [[nodiscard]] LightClusters& lightClusters() { return mClusters; }
    [[nodiscard]] bool clusteredLighting() const { return mClustered; }
    void setClusteredLighting(bool on) { mClustered = on && mClusters.ready(); }
    // Another cluster grid or capacity (bench, experiments); false when the assignment program is missing.
    bool setClusterGrid(glm::ivec3 grid, int capacity);
    // The last frame's lighting; `wait` reads this frame's cluster counters (a stall: tools and tests).
    [[nodiscard]] LightReport lightReport(bool wait);

private:
    Renderer(effect::Library& library, gl::StateTracker& state, const Logger& logger);
    Diagnostics load(const std::string& scenePath, const std::string& pipelineOverride, int camera);
    void loadModel(std::size_t objectIndex, Diagnostics& d);
    void buildObject(std::size_t index, Diagnostics& d);
    Diagnostics rebuildWorld(bool lightsChanged);
    // The render objects of scene object `object` (not a model's: those follow their pose) at its transform.
    void transformChanged(std::size_t object);
    void poseModels(float time);
    void viewModel(Diagnostics& d);
    // The light buffer and block for this frame; `assign` also lists each cluster's lights (clustered lighting).
    void uploadLights(const FrameSettings& settings, bool assign);
    [[nodiscard]] bool readsDfgTable() const;
    void bindCameraValues();
    void runScenePass(const describe::PassDesc& pass, std::size_t index, const FrameSettings& settings);
    // The framebuffer of a scene pass's target and G-buffer (attachments 0, 1, ...), or nullptr when the pass has
    // none or cannot use it this frame (its switch off, a multisampled target).
    const gl::Framebuffer* gbufferFramebuffer(const describe::PassDesc& pass, std::size_t index, RenderTarget& target);
    [[nodiscard]] bool readsUndrawnGbuffer(const describe::PassDesc& pass) const;
    // The pass's queue into `gbuffer`: objects that light themselves into attachment 0 alone, then those with a
    // `gbuffer` variant into every attachment (renderer_gbuffer.cpp).
    void drawWithGbuffer(const describe::PassDesc& pass, const gl::Framebuffer& gbuffer, std::span<const GLenum> allBuffers, const FrameBlock& frame,
                         PassCounters& counters, DrawOrder order, bool wireframe);
    void runPostPass(const describe::PassDesc& pass, std::size_t index, const FrameSettings& settings);
    void runCopyPass(const describe::PassDesc& pass);
    [[nodiscard]] bool usesCompute(const describe::PassDesc& pass) const;
    // The opaque scene's depth that later passes read (nullptr: none yet this frame, the far plane instead).
    void setSceneDepth(const gl::Texture* depth);
    FrameBlock cameraFrame(const FrameSettings& settings) const;

    effect::Library& mLibrary;
    const Logger& mLogger;
    describe::SceneDesc mScene;
    describe::PipelineDesc mPipeline;
    std::vector<std::unique_ptr<GpuMesh>> mMeshes;
    std::map<std::string, const GpuMesh*> mProcedural;
    struct PickQuery {
        int object = -1;
        gl::Query query;
    };
    std::vector<PickQuery> mPickQueries;
    std::optional<int> mPicked;  // answered, not yet taken
    gl::Texture mPickDepth;
    gl::Framebuffer mPickFramebuffer;
    int mPickCandidates = 0;
    std::string mQuality = "high";
    std::vector<std::pair<std::string, bool>> mQualitySwitches;  // what the preset changed, as it was
    std::vector<std::pair<std::string, int>> mQualitySamples;
    std::optional<float> mQualityLod;  // the pipeline's lod_pixel_error before the preset changed it
    std::vector<std::tuple<effect::Material*, std::string, std::vector<float>>> mQualityValues;
    float mFrameTime = 0.0f;  // procedural meshes by parameters (geometry::meshKey): one mesh, drawn instanced
    std::vector<RenderObject> mObjects;
    std::vector<ModelInstance> mModels;
    std::vector<std::string> mSceneFiles;
    std::vector<effect::Material*> mPostMaterials;  // per pipeline pass (nullptr for non-post passes)
    RenderTargets mTargets;
    gl::StateTracker& mState;
    gl::Buffer mLightsBuffer;
    LightClusters mClusters;
    std::vector<LightData> mLightData;
    bool mClustered = false;
    bool mWarnedOverflow = false;
    std::size_t mLightBytes = 0;
    ShadowStats mShadowStats;
    RenderWorld mWorld;
    SceneDrawer mDrawer{mState, mWorld, mObjects};
    std::vector<PassCounters> mCounters;
    gl::VertexArray mEmptyVertexArray;
    std::unique_ptr<ShadowMaps> mShadows;
    std::vector<PassTiming> mTimings;
    GpuTimers mTimers;
    EngineTextures mEngineTextures;  // what draws bind besides their materials (the scene depth: the last copy pass's this frame)
    struct GbufferFramebuffer {
        gl::Framebuffer framebuffer;
        std::uint64_t generation = 0;  // of the targets it was made of (RenderTargets::generation; 0: never made)
    };
    std::map<std::size_t, GbufferFramebuffer> mGbufferFramebuffers;  // per scene pass with a G-buffer
    std::set<std::string> mGbufferDrawn;  // G-buffer targets written this frame
    EnvironmentLighting mEnvironment;
    gl::Texture mFarDepth;                     // 1x1 depth at the far plane, when no copy pass ran
};

}  // namespace tessera::render
