// RenderScene, the part that builds it: objects placing meshes (procedural, model files) with their materials, the
// render world's buffers, the environment and the shadow layout; and what a frame asks of it (advance, environment).
#include "tessera/render/render_scene.hpp"

#include <chrono>

#include "tessera/geometry/procedural.hpp"
#include "tessera/gl/loader.hpp"
#include "tessera/render/method_choice.hpp"

namespace tessera::render {

RenderScene::~RenderScene() = default;

Result<std::unique_ptr<RenderScene>> RenderScene::create(effect::Library& library, gl::StateTracker& state, describe::SceneDesc desc,
                                                         const std::string& scenePath, int shadowBudget, const Logger& logger) {
    std::unique_ptr<RenderScene> scene(new RenderScene(library, state, logger));
    scene->mScene = std::move(desc);
    Diagnostics d = scene->build(scenePath, shadowBudget);
    if (d.hasErrors()) return d;
    return Result<std::unique_ptr<RenderScene>>(std::move(scene), std::move(d));
}

Diagnostics RenderScene::build(const std::string& scenePath, int shadowBudget) {
    Diagnostics d;
    mFiles = {mLibrary.roots().resolve(scenePath), mLibrary.roots().resolve(mScene.pipeline)};
    if (mScene.environment.source == describe::EnvironmentSource::Image) mFiles.push_back(mLibrary.roots().resolve(mScene.environment.image));
    for (std::size_t i = 0; i < mScene.objects.size(); ++i) buildObject(i, d);
    if (mScene.modelView.active) viewModel(d);
    if (d.hasErrors()) return d;
    const gl::DeviceInfo device = gl::queryDeviceInfo();
    if (device.maxVertexStorageBlocks < 1) {
        d.error(SourcePos{scenePath}, "this renderer (" + device.renderer +
                                          ") reads no storage buffer in the vertex stage (GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS = 0); "
                                          "every object's transform comes from one (shaders/include/tessera/object.glsl)");
        return d;
    }
    d.append(rebuildWorld(false));
    d.append(mEnvironment.prepare(mLibrary, mState, readsDfgTable()));
    d.append(mEnvironment.update(mScene, mLibrary, mState));
    if (d.hasErrors()) return d;
    mShadows = std::make_unique<ShadowMaps>();
    mShadows->setBudget(shadowBudget);
    layOutShadows();
    const MethodChoice choice = chooseMethods(device, mLibrary.viewportLayerSupported());
    mWorld.gpuCulling = choice.gpuCulling && mWorld.gpuCullingAvailable();
    mShadows->setDefaultCubeMethod(choice.cube);
    return d;
}

const GpuMesh* RenderScene::uploadMesh(const describe::Object& o, const asset::MeshData& mesh, Diagnostics& d) {
    if (mesh.vertices.empty() || mesh.indices.empty()) {
        d.error(o.pos, "object '" + o.name + "' has an empty mesh");
        return nullptr;
    }
    mMeshes.push_back(std::make_unique<GpuMesh>(GpuMesh::upload(mesh, o.name)));
    return mMeshes.back().get();
}

// A render object for scene object `o` at its transform: `mesh` drawn with `material`, whose tessellation must fit.
void RenderScene::placeMesh(const describe::Object& o, const GpuMesh* mesh, effect::Material* material, Diagnostics& d) {
    const bool tessellated = material->effect().desc().tessellated();
    if (tessellated != mesh->patches) {
        d.error(o.mesh.pos, "object '" + o.name + "': " +
                                (tessellated ? std::string("its effect is tessellated and needs a patch_grid mesh")
                                             : std::string("a patch_grid mesh needs a tessellated effect (tess_control and tess_evaluation stages)")));
        return;
    }
    if (mesh->patches && mesh->patchVertices != material->effect().desc().patchVertices)
        d.error(o.mesh.pos, "object '" + o.name + "': mesh patches have " + std::to_string(mesh->patchVertices) + " control points but the effect expects " +
                                std::to_string(material->effect().desc().patchVertices));
    RenderObject r;
    r.name = o.name;
    r.mesh = mesh;
    r.material = material;
    r.model = o.transform.matrix();
    r.worldBounds = transformBounds(r.mesh->bounds, r.model);
    r.queue = o.queue;
    r.castShadows = o.castShadows;
    r.animated = material->effect().desc().animated;
    r.slot = static_cast<int>(mObjects.size());
    r.object = static_cast<int>(&o - mScene.objects.data());
    mObjects.push_back(r);
}

// An object places a model (loadModel) or a procedural mesh; procedural meshes of equal parameters are one mesh (so
// their objects can be drawn instanced).
void RenderScene::buildObject(std::size_t index, Diagnostics& d) {
    const describe::Object& o = mScene.objects[index];
    if (o.model) {
        loadModel(index, d);
        return;
    }
    auto material = mLibrary.material(o.material);
    d.append(material.diagnostics());
    if (!material) {
        d.add({Severity::Note, o.materialPos, "while loading material of object '" + o.name + "'", {}, {}});
        return;
    }
    const std::string key = geometry::meshKey(o.mesh);
    auto [it, inserted] = mProcedural.try_emplace(key, nullptr);
    if (inserted) it->second = uploadMesh(o, geometry::makeMesh(o.mesh), d);
    if (it->second) placeMesh(o, it->second, *material, d);
}

Diagnostics RenderScene::rebuildWorld(bool lightsChanged) {
    std::vector<const GpuMesh*> meshes;
    for (const auto& m : mMeshes) meshes.push_back(m.get());
    Diagnostics d = mWorld.build(mObjects, meshes, mState, &mLibrary);
    // Shadow caches hash their casters each frame; a new light list needs its maps laid out again.
    if (lightsChanged) layOutShadows();
    return d;
}

void RenderScene::layOutShadows() {
    if (mShadows) mShadows->configure(mScene, mLibrary.viewportLayerSupported());
}

void RenderScene::setShadowBudget(int lights) {
    mShadows->setBudget(lights);
    layOutShadows();
}

bool RenderScene::setGpuCulling(bool on) {
    if (on && !mWorld.gpuCullingAvailable()) return false;
    mWorld.gpuCulling = on;
    return true;
}

// The DFG table is built when a material first reads it (the PBR effect), at load or after a hot reload.
bool RenderScene::readsDfgTable() const {
    for (const RenderObject& o : mObjects)
        if (const effect::CompiledProgram* p = o.material->drawProgram(describe::PassKind::Forward); p && p->engineUnit("tessera_dfgLut") >= 0) return true;
    return false;
}

void RenderScene::advance(float time, float lodPixelError, float lodPixelScale) {
    mWorld.lodPixelError = lodPixelError;
    mWorld.lodPixelScale = lodPixelScale;
    const auto poseStart = std::chrono::steady_clock::now();
    poseModels(time);
    mPoseMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - poseStart).count();
    // Object blocks: only those whose transform changed since the last frame are written.
    mWorld.beginFrame();
    mWorld.update(mObjects);
    mWorld.updateDeformers(mJointMatrices, mMorphDeltas, mMorphWeights);
}

bool RenderScene::updateEnvironment() {
    // The environment follows its sun: an edit of either rebuilds it here (a failure is reported once).
    const int builds = mEnvironment.builds();
    if (Diagnostics d = mEnvironment.update(mScene, mLibrary, mState); d.hasErrors()) mLogger.error(d.str());
    if (!mEnvironment.dfgLut() && readsDfgTable())
        if (Diagnostics d = mEnvironment.prepare(mLibrary, mState, true); d.hasErrors()) mLogger.error(d.str());
    return mEnvironment.builds() != builds;
}

}  // namespace tessera::render
