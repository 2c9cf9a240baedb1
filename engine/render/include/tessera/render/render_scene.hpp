#pragma once
// What is drawn: the render objects a scene description places (meshes, models and their node trees), its lights,
// its environment, the render world's object data and the shadow maps laid out for its lights. Built from a
// describe::SceneDesc; changed only through the edit API below, each call of which keeps every invariant itself
// (render-world buffers, shadow layout, light indices, the environment) and writes the change into the description
// it exposes read-only (for saving and for panels). A FrameRenderer draws it; neither knows the other's insides
// beyond the few things a frame does to a scene (pose it, write its blocks, render its shadow maps, build its
// environment), which are private to the two.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tessera/core/log.hpp"
#include "tessera/core/result.hpp"
#include "tessera/describe/scene_desc.hpp"
#include "tessera/effect/library.hpp"
#include "tessera/gl/render_state.hpp"
#include "tessera/render/environment.hpp"
#include "tessera/render/gpu_mesh.hpp"
#include "tessera/render/render_object.hpp"
#include "tessera/render/blocks.hpp"
#include "tessera/render/render_world.hpp"
#include "tessera/render/shadow_maps.hpp"

namespace tessera::asset {
struct ModelData;
struct ModelNode;
struct ModelLight;
struct ModelCamera;
}  // namespace tessera::asset

namespace tessera::render {

// A scene object that places a whole model: its node tree (posed each frame when animated) places its
// render objects and lights, under the object's own transform.
struct ModelInstance {
    std::size_t object = 0;                      // index into the scene's objects
    std::shared_ptr<const asset::ModelData> data;
    std::vector<asset::ModelNode> pose;          // node locals now
    // What it plays (the placement's choices resolved): none holds the rest pose.
    struct Playing {
        int animation = 0;                       // into data->animations
        float speed = 1.0f, offset = 0.0f, weight = 1.0f;
        bool loop = true;
    };
    std::vector<Playing> playing;
    std::vector<glm::mat4> world;                // node world transforms now (model space)
    std::vector<bool> shown;                     // per node now: it and every node above it visible (KHR_node_visibility)
    glm::mat4 placement{1.0f};                   // the scene object's transform now
    // One pose per animation while several blend: each starts at rest, and only what its channels animate changes.
    std::vector<std::vector<asset::ModelNode>> blended;
    std::vector<std::pair<std::size_t, int>> lights;  // (index into the scene's lights, model light)
    // KHR_animation_pointer targets: per model material every copy its parts draw with (rigid, skinned, morphed), and
    // the instance's own lights and cameras as animated now.
    std::vector<std::vector<effect::Material*>> materials;
    std::vector<asset::ModelLight> lightState;
    std::vector<asset::ModelCamera> cameraState;
    bool pointers = false;                       // some animation it plays has pointer channels
};

// The library key of glTF material `index` of model file `modelPath` placed as scene object `object`
// ("<path>#gltf:<object>:<index>"): each placement's materials are its own, edited and saved by that key.
[[nodiscard]] inline std::string modelMaterialKey(const std::string& modelPath, const std::string& object, std::size_t index) {
    return modelPath + "#gltf:" + object + ":" + std::to_string(index);
}

class RenderScene {
public:
    // Builds everything `desc` places (read from `scenePath`): meshes uploaded, materials made, models imported and
    // posed at time 0, the render world's buffers, the environment, shadow maps for `shadowBudget` point and spot
    // lights (the pipeline's lighting.shadow_budget). All problems come back at once; with errors there is no scene.
    static Result<std::unique_ptr<RenderScene>> create(effect::Library& library, gl::StateTracker& state, describe::SceneDesc desc,
                                                       const std::string& scenePath, int shadowBudget, const Logger& logger);
    ~RenderScene();
    RenderScene(const RenderScene&) = delete;
    RenderScene& operator=(const RenderScene&) = delete;

    // What the scene says now, edits included (model lights posed, a model viewer's camera).
    [[nodiscard]] const describe::SceneDesc& desc() const { return mScene; }
    [[nodiscard]] const std::vector<RenderObject>& objects() const { return mObjects; }
    [[nodiscard]] const std::vector<ModelInstance>& models() const { return mModels; }
    // What KHR_lights_punctual light `l` (as animated now) sets on a scene light: colour, power (glTF's units are the
    // scene's), range (an infinite one ends where the light falls to 1/1000) and full cone angles.
    static void applyModelLight(const asset::ModelLight& l, describe::Light& out);
    // Vertex-influence evaluations a frame may spend on exact bounds of deformed meshes (the rest get conservative
    // ones: the union of joints' shares, the sum of morph targets' ranges). Tests and bench set it.
    static constexpr std::size_t kExactBoundsBudget = 100'000;  // about 0.6 ms on the H200 host's CPU
    void setExactBoundsBudget(std::size_t evaluations) { mExactBoundsBudget = evaluations; }
    // CPU time of the last frame's posing (animation sampling, node transforms, joint matrices, morph weights, bounds).
    [[nodiscard]] double poseMs() const { return mPoseMs; }
    // The last frame's posing in its three steps: animation sampling and node transforms, joint matrices and active morph
    // targets (with rigid parts' transforms), bounds.
    struct PoseTimes {
        double animateMs = 0.0, jointsMs = 0.0, boundsMs = 0.0;
    };
    [[nodiscard]] const PoseTimes& poseTimes() const { return mPoseTimes; }
    // Joint matrices of every skinned object at the current pose (model space; RenderObject::firstJoint indexes them).
    [[nodiscard]] const std::vector<glm::mat4>& jointMatrices() const { return mJointMatrices; }
    [[nodiscard]] const ShadowMaps& shadows() const { return *mShadows; }
    [[nodiscard]] const RenderWorld& world() const { return mWorld; }
    [[nodiscard]] const EnvironmentLighting& environment() const { return mEnvironment; }
    // Files whose change means a rebuild: the scene, its pipeline, the environment image, model files and their
    // buffers (resolved; hot reload compares them).
    [[nodiscard]] const std::vector<std::string>& files() const { return mFiles; }
    // Light `light` of desc().lights came with a model (KHR_lights_punctual), not from the scene file.
    [[nodiscard]] bool modelLight(std::size_t light) const;
    // A model file viewed directly (the model viewer): its camera and lights were made for it.
    [[nodiscard]] bool modelView() const { return mScene.modelView.active; }

    // ---- The edit API (editors, tools, tests). Out-of-range indices change nothing. ----
    // Scene object `object` moved (a model's tree follows in the next frame's pose), renamed, casting shadows or not.
    void setTransform(std::size_t object, const describe::Transform& transform);
    void setObjectName(std::size_t object, const std::string& name);
    void setCastShadows(std::size_t object, bool casts);
    // What model instance `model` (models()) plays: animation `animation` of its file, looping at speed 1 (-1: its
    // rest pose). The scene description follows (the object's model animation).
    void setAnimation(std::size_t model, int animation);
    // Every render object of scene object `object` (its model's parts too, not its debug views) drawn with `material`;
    // an error and nothing changed when the material's tessellation does not fit a mesh.
    [[nodiscard]] Diagnostics setMaterial(std::size_t object, effect::Material* material);
    void setCamera(const describe::Camera& camera) { mScene.camera = camera; }
    // The environment and ambient light (rebuilt in the next frame when what it is made of changed).
    void setEnvironment(const describe::Environment& environment, const glm::vec3& ambient);
    // An object put into the scene at `index` (at most the object count), built as a load builds it (mesh, material,
    // a model with its lights); with errors nothing of it stays. removeObject takes one out with what it placed.
    // Either rebuilds the render world's buffers.
    [[nodiscard]] Diagnostics insertObject(std::size_t index, describe::Object object);
    void removeObject(std::size_t index);
    // The debug views (debugViewBit flags) over scene object `object`, replacing those it had; its tessellated meshes
    // get none. The views go with the object (removeObject).
    [[nodiscard]] Diagnostics setDebugViews(std::size_t object, unsigned views);
    [[nodiscard]] unsigned debugViews(std::size_t object) const;
    // Scene object `object` hidden (not drawn anywhere, casting nothing, not picked) or shown again.
    void setHidden(std::size_t object, bool hidden);
    [[nodiscard]] bool hidden(std::size_t object) const;
    // Whether a shown object's forward program reads the engine texture `name` ("tessera_sceneColor": transmission).
    [[nodiscard]] bool readsEngineTexture(const std::string& name) const;
    // Light `index` replaced by `light`; the shadow maps are laid out again when the change needs it
    // (shadowLayoutChanged: shadows switched, another kind of map - a spot's cone across kMaxSpot2DAngle -, size or
    // cascade count). The only way an editor changes a light.
    void setLight(std::size_t index, const describe::Light& light);
    // A light put into the scene's lights at `index`, or taken out (shadow maps laid out again).
    void insertLight(std::size_t index, describe::Light light);
    void removeLight(std::size_t index);

    // ---- How it is drawn (benchmarks and experiments; the defaults come from chooseMethods). ----
    // The render world's reference paths: one draw per object (instancing off), nothing culled (culling off).
    void setInstancing(bool on) { mWorld.instancing = on; }
    void setCulling(bool on) { mWorld.culling = on; }
    // Frustum culling by a compute pass; false (and the reason in gpuCullingProblems) when it cannot be built.
    bool setGpuCulling(bool on);
    [[nodiscard]] bool gpuCullingAvailable() { return mWorld.gpuCullingAvailable(); }
    [[nodiscard]] const Diagnostics& gpuCullingProblems() const { return mWorld.gpuCullingProblems(); }
    // Cube maps of lights with method `auto` drawn by `method` (the maps are laid out again).
    void setCubeMethod(CubeMethod method) {
        mShadows->setDefaultCubeMethod(method);
        layOutShadows();
    }
    // Point and spot lights shadowed per frame; the maps are laid out again.
    void setShadowBudget(int lights);
    void setShadowCaching(bool on) { mShadows->setCaching(on); }
    // Every shadow map drawn again in the next frame (hot reload: a caster's shader changed).
    void invalidateShadows() { mShadows->invalidate(); }
    // The environment built again in the next frame (benchmarks measure the build).
    void invalidateEnvironment() { mEnvironment.invalidate(); }

private:
    friend class FrameRenderer;  // poses it, writes its object blocks, renders its shadow maps, builds its environment

    RenderScene(effect::Library& library, gl::StateTracker& state, const Logger& logger) : mLibrary(library), mLogger(logger), mState(state) {}
    Diagnostics build(const std::string& scenePath, int shadowBudget);
    void buildObject(std::size_t index, Diagnostics& d);
    const GpuMesh* uploadMesh(const describe::Object& o, const asset::MeshData& mesh, Diagnostics& d);
    void placeMesh(const describe::Object& o, const GpuMesh* mesh, effect::Material* material, Diagnostics& d);
    // Models (render_scene_models.cpp): imported, then placed by their node tree or with the object's effect material.
    void loadModel(std::size_t objectIndex, Diagnostics& d);
    void placeModelNodes(const describe::Object& o, ModelInstance& instance, int instanceIndex, Diagnostics& d);
    void placeWithEffectMaterial(const describe::Object& o, const asset::ModelData& model, Diagnostics& d);
    void addModelLights(const describe::Object& o, ModelInstance& instance, Diagnostics& d);
    void viewModel(Diagnostics& d);
    Diagnostics rebuildWorld(bool lightsChanged);
    void layOutShadows();
    // The render objects of scene object `object` (not a model's: those follow their pose) at its transform.
    void transformChanged(std::size_t object);
    void poseModels(float time);
    static void animate(ModelInstance& instance, float time);
    // The instance's KHR_animation_pointer channels at scene time `time`: material values, its lights, the viewed camera.
    void animatePointers(ModelInstance& instance, float time);
    // Whether what the instance plays has pointer channels (ModelInstance::pointers).
    static bool playsPointers(const ModelInstance& instance);
    int mViewCamera = -1;                        // the model camera a model view looks through (-1: none)
    // A skinned or morphed object's active morph targets, joint matrices and transform, then its bounds
    // (render_scene_deform.cpp). Exact bounds cost vertices x influences: a frame spends at most kExactBoundsBudget on
    // them, the rest get conservative ones.
    void deform(RenderObject& r, const ModelInstance& instance);
    void deformedBounds(RenderObject& r, const ModelInstance& instance, std::size_t& exactBoundsBudget);
    PoseTimes mPoseTimes;
    double mPoseMs = 0.0;
    std::size_t mExactBoundsBudget = kExactBoundsBudget;
    [[nodiscard]] bool readsDfgTable() const;

    // For the frame: models posed at `time`, levels of detail chosen by `lodPixelError` at `lodPixelScale` pixels per
    // radian, the object blocks of what moved written.
    void advance(float time, float lodPixelError, float lodPixelScale);
    // The environment rebuilt when what it is made of changed (and the DFG table made once a material reads it);
    // true when it was built. Failures are logged.
    bool updateEnvironment();

    effect::Library& mLibrary;
    const Logger& mLogger;
    gl::StateTracker& mState;
    describe::SceneDesc mScene;
    std::vector<std::unique_ptr<GpuMesh>> mMeshes;
    std::map<std::string, const GpuMesh*> mProcedural;  // procedural meshes by parameters (geometry::meshKey): one mesh, drawn instanced
    std::vector<RenderObject> mObjects;
    std::vector<ModelInstance> mModels;
    // A model file is imported once and its meshes uploaded once, however many objects place it (a crowd of 1000
    // shares one copy); keyed by the resolved path. A failed import is kept too (each placement reports its errors).
    struct ImportedModel {
        std::shared_ptr<const asset::ModelData> data;
        Diagnostics problems;                        // the import's messages (warnings reported at the first placement)
        bool uploaded = false;
        std::vector<const GpuMesh*> meshes;          // per model mesh (null: nothing to draw)
        std::vector<std::uint32_t> morphDeltas;      // where each morphed mesh's displacements start in mMorphDeltas
    };
    std::map<std::string, ImportedModel> mImported;  // by importKey
    [[nodiscard]] std::string importKey(const describe::ModelPlacement& placement) const;
    ImportedModel& imported(const describe::ModelPlacement& placement, Diagnostics& d);
    std::vector<glm::mat4> mJointMatrices;
    std::vector<MorphDelta> mMorphDeltas;      // every morphed model mesh's displacements, target-major, once per mesh
    std::vector<glm::uvec2> mMorphWeights;     // per morphed object, one slot per target: (its displacements, weight bits)
    std::vector<glm::vec3> mMorphScratch;      // a deformed mesh's positions, for its bounds
    std::vector<std::string> mFiles;
    RenderWorld mWorld;
    std::unique_ptr<ShadowMaps> mShadows;
    EnvironmentLighting mEnvironment;
};

}  // namespace tessera::render
