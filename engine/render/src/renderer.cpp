#include "tessera/render/renderer.hpp"

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <map>
#include <chrono>
#include <cstring>

#include <glm/gtc/matrix_inverse.hpp>

#include "tessera/asset/model_import.hpp"
#include "tessera/core/clock.hpp"
#include "tessera/core/text.hpp"
#include "tessera/gl/loader.hpp"
#include "tessera/render/method_choice.hpp"
#include "tessera/geometry/procedural.hpp"

namespace tessera::render {

using namespace describe;  // the descriptions this module builds from

namespace {



const char* imageFormatName(TargetFormat format) {
    switch (format) {
        case TargetFormat::Rgba8: return "rgba8";
        case TargetFormat::Rgba16f: return "rgba16f";
        case TargetFormat::Rgba32f: return "rgba32f";
        case TargetFormat::R32f: return "r32f";
        case TargetFormat::Depth: return "r32f";
    }
    return "rgba16f";
}

}  // namespace

Renderer::Renderer(effect::Library& library, gl::StateTracker& state, const Logger& logger) : mLibrary(library), mLogger(logger), mState(state) {}
Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::create(effect::Library& library, gl::StateTracker& state, const std::string& scenePath, const Logger& logger,
                                                   const std::string& pipelineOverride, int camera) {
    std::unique_ptr<Renderer> renderer(new Renderer(library, state, logger));
    Diagnostics d = renderer->load(scenePath, pipelineOverride, camera);
    if (d.hasErrors()) return d;
    return Result<std::unique_ptr<Renderer>>(std::move(renderer), std::move(d));
}

// Objects place meshes; procedural meshes of equal parameters are one mesh (so their objects can be drawn
// instanced), model meshes are uploaded once per model.
void Renderer::buildObject(std::size_t index, Diagnostics& d) {
    auto placeObject = [&](const describe::Object& o, const GpuMesh* mesh, effect::Material* material) {
        const bool tessellated = material->effect().desc().tessellated();
        if (tessellated != mesh->patches) {
            d.error(o.mesh.pos, "object '" + o.name + "': " +
                                    (tessellated ? std::string("its effect is tessellated and needs a patch_grid mesh")
                                                 : std::string("a patch_grid mesh needs a tessellated effect (tess_control and tess_evaluation stages)")));
            return;
        }
        if (mesh->patches && mesh->patchVertices != material->effect().desc().patchVertices)
            d.error(o.mesh.pos, "object '" + o.name + "': mesh patches have " + std::to_string(mesh->patchVertices) +
                                    " control points but the effect expects " + std::to_string(material->effect().desc().patchVertices));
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
    };
    auto upload = [&](const describe::Object& o, const asset::MeshData& mesh) -> const GpuMesh* {
        if (mesh.vertices.empty() || mesh.indices.empty()) {
            d.error(o.pos, "object '" + o.name + "' has an empty mesh");
            return nullptr;
        }
        mMeshes.push_back(std::make_unique<GpuMesh>(GpuMesh::upload(mesh, o.name)));
        return mMeshes.back().get();
    };
    auto addObject = [&](const describe::Object& o, const asset::MeshData& mesh, effect::Material* material) {
        if (const GpuMesh* uploaded = upload(o, mesh)) placeObject(o, uploaded, material);
    };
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
    if (o.mesh.kind != describe::MeshKind::Model) {
        const std::string key = geometry::meshKey(o.mesh);
        auto [it, inserted] = mProcedural.try_emplace(key, nullptr);
        if (inserted) it->second = upload(o, geometry::makeMesh(o.mesh));
        if (it->second) placeObject(o, it->second, *material);
        return;
    }
    auto model = asset::importModel(mLibrary.roots().resolve(o.mesh.model), {.roots = &mLibrary.roots()});
    if (!model) {
        for (const Diagnostic& diag : model.diagnostics().items())
            d.add({diag.severity, o.mesh.pos, "cannot load model '" + o.mesh.model + "': " + diag.message, {diag.pos}, {}});
        return;
    }
    mSceneFiles.insert(mSceneFiles.end(), model->files.begin(), model->files.end());
    for (const asset::EmbeddedImage& image : model->images) mLibrary.textures().addEmbedded(image);
    std::vector<int> meshMaterial;
    const std::vector<asset::MeshData> meshes = model->flattened(meshMaterial);
    for (std::size_t i = 0; i < meshes.size(); ++i) {
        effect::Material* used = *material;
        const int materialIndex = meshMaterial[i];
        if (materialIndex >= 0 && static_cast<std::size_t>(materialIndex) < model->materials.size()) {
            auto derived = mLibrary.modelMaterial(o.material, model->materials[static_cast<std::size_t>(materialIndex)]);
            d.append(derived.diagnostics());
            if (derived) used = *derived;
        }
        addObject(o, meshes[i], used);
    }
}

Diagnostics Renderer::load(const std::string& scenePath, const std::string& pipelineOverride, int camera) {
    Diagnostics d;
    auto sceneDesc = describe::loadScene(scenePath, mLibrary.roots(), camera);
    if (!sceneDesc) return sceneDesc.diagnostics();
    d.append(sceneDesc.diagnostics());  // warnings (e.g. an old shadow bias key)
    mScene = sceneDesc.take();
    if (!pipelineOverride.empty()) mScene.pipeline = pipelineOverride;
    auto pipeline = loadPipeline(mScene.pipeline, mLibrary.roots());
    if (!pipeline) return pipeline.diagnostics();
    mPipeline = pipeline.take();

    mSceneFiles = {mLibrary.roots().resolve(scenePath), mLibrary.roots().resolve(mScene.pipeline)};
    if (mScene.environment.source == EnvironmentSource::Image) mSceneFiles.push_back(mLibrary.roots().resolve(mScene.environment.image));
    for (std::size_t i = 0; i < mScene.objects.size(); ++i) buildObject(i, d);
    if (mScene.modelView.active) viewModel(d);
    mPostMaterials.assign(mPipeline.passes.size(), nullptr);
    for (std::size_t i = 0; i < mPipeline.passes.size(); ++i) {
        const PassDesc& pass = mPipeline.passes[i];
        if (pass.type != PassType::Post) continue;
        // A compute form writes its target through an image the engine declares with the target's format.
        const TargetDesc* t = mPipeline.target(pass.target);
        auto material = mLibrary.passMaterial(mPipeline.path + "#" + std::to_string(i), pass.effect, pass.parameters,
                                              t ? imageFormatName(t->format) : std::string(), pass.axes);
        d.append(material.diagnostics());
        if (material) mPostMaterials[i] = *material;
    }
    if (d.hasErrors()) return d;

    mDrawer.setup();
    mLightsBuffer = gl::Buffer("lights block", sizeof(LightsBlock));
    const gl::DeviceInfo device = gl::queryDeviceInfo();
    if (device.maxVertexStorageBlocks < 1) {
        d.error(SourcePos{scenePath}, "this renderer (" + device.renderer +
                                          ") reads no storage buffer in the vertex stage (GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS = 0); "
                                          "every object's transform comes from one (shaders/include/tessera/object.glsl)");
        return d;
    }
    {
        std::vector<const GpuMesh*> meshes;
        for (const auto& m : mMeshes) meshes.push_back(m.get());
        d.append(mWorld.build(mObjects, meshes, mState, &mLibrary));
    }
    mEmptyVertexArray = gl::VertexArray("fullscreen triangle");
    d.append(mEnvironment.prepare(mLibrary, mState, readsDfgTable()));
    d.append(mEnvironment.update(mScene, mLibrary, mState));
    if (d.hasErrors()) return d;
    mFarDepth = gl::Texture("far-plane depth", GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, 1, 1, 1);
    mFarDepth.clear(1.0f);
    mShadows = std::make_unique<ShadowMaps>();
    mShadows->setBudget(mPipeline.lighting.shadowBudget);
    mShadows->configure(mScene, mLibrary.viewportLayerSupported());
    // Members that stay where they are for the renderer's life (textures remade in place keep their address).
    mEngineTextures = {&mShadows->maps2D(), &mShadows->mapsCube(), &mFarDepth,
                       &mLibrary.textures().sampler({describe::Filter::Nearest, describe::Wrap::Clamp, 1.0f}), &mEnvironment,
                       &mLibrary.textures().sampler({describe::Filter::Linear, describe::Wrap::Clamp, 1.0f}),
                       &mLibrary.textures().sampler({describe::Filter::Trilinear, describe::Wrap::Clamp, 1.0f})};
    mDrawer.setEngineTextures(mEngineTextures);
    const MethodChoice choice = chooseMethods(device, mLibrary.viewportLayerSupported());
    mWorld.gpuCulling = choice.gpuCulling && mWorld.gpuCullingAvailable();
    mShadows->setDefaultCubeMethod(choice.cube);
    {
        const describe::LightingDesc& lighting = mPipeline.lighting;
        d.append(mClusters.prepare(mLibrary, mState, lighting.grid, lighting.capacity));
        const bool clustered = lighting.method == describe::LightingDesc::Method::Auto ? choice.clusteredLighting
                                                                                      : lighting.method == describe::LightingDesc::Method::Clustered;
        setClusteredLighting(clustered);
        if (clustered && !mClusters.ready() && mPipeline.lighting.method == describe::LightingDesc::Method::Clustered)
            d.warning(lighting.pos, "clustered lighting is not available (" + mClusters.problems().str() + "); every pixel loops over every light");
    }
    if (mPipeline.postFormAuto) mPipeline.computeByDefault = choice.computePost;
    if (mPipeline.depthPrepassAuto) mPipeline.depthPrepass = choice.depthPrepass;
    mLogger.debug(choice.why);
    return d;
}

// The DFG table is built when a material first reads it (the PBR effect), at load or after a hot reload.
bool Renderer::readsDfgTable() const {
    for (const RenderObject& o : mObjects)
        if (const effect::CompiledProgram* p = o.material->drawProgram(describe::PassKind::Forward); p && p->engineUnit("tessera_dfgLut") >= 0) return true;
    return false;
}

FrameBlock Renderer::cameraFrame(const FrameSettings& settings) const {
    FrameBlock f;
    const float aspect = static_cast<float>(settings.width) / static_cast<float>(std::max(1, settings.height));
    f.view = mScene.camera.view();
    f.projection = mScene.camera.projection(aspect);
    f.viewProjection = f.projection * f.view;
    f.inverseViewProjection = glm::inverse(f.viewProjection);
    f.cameraViewProjection = f.viewProjection;
    f.cameraPosition = glm::vec4(mScene.camera.position, settings.time);
    f.viewport = {static_cast<float>(settings.width), static_cast<float>(settings.height), 1.0f / static_cast<float>(settings.width),
                  1.0f / static_cast<float>(std::max(1, settings.height))};
    f.cameraViewport = f.viewport;
    f.clip = {mScene.camera.nearPlane, mScene.camera.farPlane, 0.0f, 0.0f};
    return f;
}

void Renderer::uploadLights(const FrameSettings& settings, bool assign) {
    LightsBlock block;
    mLightData.assign(mScene.lights.size(), LightData{});
    int directional = 0;
    for (std::size_t i = 0; i < mScene.lights.size(); ++i) {
        const describe::Light& l = mScene.lights[i];
        LightData& out = mLightData[i];
        const float type = l.type == describe::LightType::Directional ? 0.0f : l.type == describe::LightType::Point ? 1.0f : 2.0f;
        out.positionType = glm::vec4(l.position, type);
        out.directionRange = glm::vec4(l.direction, l.range);
        out.colorPower = glm::vec4(l.color, l.power);
        out.attenuation = glm::vec4(l.attenuation, 0.0f);
        out.spot = {std::cos(glm::radians(l.innerAngleDegrees * 0.5f)), std::cos(glm::radians(l.outerAngleDegrees * 0.5f)), -1.0f, 0.0f};
        // The loader keeps directional lights within the list; one made so at run time (an editor) lights nothing.
        if (l.type == describe::LightType::Directional && directional < static_cast<int>(describe::kMaxDirectionalLights)) {
            block.directional[directional / 4][directional % 4] = static_cast<int>(i);
            ++directional;
        }
    }
    mShadows->describe(mScene, mLightData, block);
    block.count = glm::ivec4(static_cast<int>(mScene.lights.size()), directional, mClustered ? kLightingClustered : kLightingReference, 0);
    const FrameBlock camera = cameraFrame(settings);
    mClusters.describe(block, camera.view, camera.projection, mScene.camera.nearPlane, mScene.camera.farPlane);
    block.ambient = glm::vec4(mScene.ambient, 0.0f);
    mEnvironment.fill(block);
    if (const describe::Fog& fog = mScene.environment.fog; mScene.environment.present && fog.density > 0.0f) {
        block.fog = glm::vec4(fog.density, fog.height, fog.falloff > 0.0f ? 1.0f / fog.falloff : 0.0f, 1.0f);
        block.fogColor = glm::vec4(fog.color, 0.0f);
    }
    mLightsBuffer.update(0, sizeof block, &block);
    mState.bindUniformBuffer(effect::block::kLights, mLightsBuffer.id(), 0, sizeof(LightsBlock));
    mClusters.upload(mLightData);
    mLightBytes = (assign ? 0 : mLightBytes) + mClusters.bytesUploaded();  // the frame's first upload assigns
    if (assign && mClustered) {
        mClusters.assign();
        const ClusterStats stats = mClusters.stats(false);
        if (stats.valid && stats.overflowing > 0 && !mWarnedOverflow) {
            mWarnedOverflow = true;
            mLogger.warning(mPipeline.path + ": " + std::to_string(stats.overflowing) + " of " + std::to_string(stats.clusters) +
                            " light clusters are reached by more lights than their capacity (" + std::to_string(stats.capacity) + ", at most " +
                            std::to_string(stats.maxInCluster) + " reach one); the lights past it are left out there. Raise "
                            "lighting.cluster_capacity or give the lights smaller ranges");
        }
    }
    mClusters.bind(mState);
}

bool Renderer::setClusterGrid(glm::ivec3 grid, int capacity) {
    if (Diagnostics d = mClusters.prepare(mLibrary, mState, grid, capacity); d.hasErrors()) mLogger.error(d.str());
    mWarnedOverflow = false;
    mClustered = mClustered && mClusters.ready();
    return mClusters.ready();
}

LightReport Renderer::lightReport(bool wait) {
    LightReport r;
    r.lights = static_cast<int>(mScene.lights.size());
    for (const describe::Light& l : mScene.lights) r.directional += l.type == describe::LightType::Directional ? 1 : 0;
    r.clustered = mClustered;
    r.grid = mClusters.grid();
    if (mClustered) r.clusters = mClusters.stats(wait);
    r.shadowed = mShadowStats.shadowed;
    r.overBudget = mShadowStats.overBudget;
    r.budget = mShadows->budget();
    r.bytesUploaded = mLightBytes;
    return r;
}

namespace {
std::string formatted(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.1f", v);
    return buffer;
}
}  // namespace

std::string LightReport::str() const {
    std::string s = "lights: " + std::to_string(lights) + " (" + std::to_string(directional) + " directional), ";
    if (!clustered) {
        s += "reference loop (every pixel over every light)";
    } else {
        s += "clustered " + std::to_string(grid.x) + "x" + std::to_string(grid.y) + "x" + std::to_string(grid.z);
        if (clusters.valid)
            s += ": " + std::to_string(clusters.listed) + " listed, " + formatted(clusters.clusters ? double(clusters.listed) / clusters.clusters : 0.0) +
                 " per cluster on average, at most " + std::to_string(clusters.maxInCluster) + " (capacity " + std::to_string(clusters.capacity) +
                 ", " + std::to_string(clusters.overflowing) + " clusters over it)";
    }
    s += "; " + std::to_string(bytesUploaded) + " bytes of lights uploaded; shadows for " + std::to_string(shadowed) + " point/spot lights (budget " + std::to_string(budget) + ", " + std::to_string(overBudget) +
         " more want one)";
    return s;
}

void Renderer::setSceneDepth(const gl::Texture* depth) {
    mEngineTextures.sceneDepth = depth ? depth : &mFarDepth;
    mDrawer.setEngineTextures(mEngineTextures);
}

void Renderer::runScenePass(const PassDesc& pass, std::size_t index, const FrameSettings& settings) {
    RenderTarget* target = mTargets.find(pass.target);
    if (!target) return;
    const gl::Framebuffer* gbuffer = gbufferFramebuffer(pass, index, *target);
    const gl::Framebuffer& framebuffer = gbuffer ? *gbuffer : target->drawInto();
    // Attachment 0 is the target; 1... the G-buffer, which only objects with a `gbuffer` variant write.
    std::vector<GLenum> allBuffers{GL_COLOR_ATTACHMENT0};
    for (std::size_t k = 0; gbuffer && k < pass.gbuffer.size(); ++k) allBuffers.push_back(static_cast<GLenum>(GL_COLOR_ATTACHMENT1 + k));
    if (gbuffer) gbuffer->drawBuffers(allBuffers);
    mState.bindFramebuffer(framebuffer.id());
    mState.viewport(0, 0, target->width, target->height);
    if (pass.clearColor || pass.clearDepth || gbuffer) {
        // Clears obey the write masks: open them first.
        gl::RasterState open;
        open.colorWrite = true;
        open.depthWrite = true;
        mState.apply(open);
        if (pass.clearColor) framebuffer.clearColor(&pass.clearColor->x);
        if (pass.clearDepth && target->depth) framebuffer.clearDepth(1.0f);
        // Zero is "nothing for the lighting pass here" (tessera/gbuffer.glsl).
        const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        for (std::size_t k = 1; gbuffer && k < allBuffers.size(); ++k) framebuffer.clearColor(zero, static_cast<int>(k));
    }
    FrameSettings sized = settings;
    sized.width = target->width;
    sized.height = target->height;
    const FrameBlock frame = cameraFrame(sized);
    mDrawer.setFrameBlock(frame);
    PassCounters counters{pass.name.empty() ? std::string(enumName(pass.queue)) : pass.name};
    const describe::Queue queue = pass.queue;
    const DrawOrder order = queue == describe::Queue::Transparent ? DrawOrder::BackToFront : DrawOrder::State;
    mDrawer.setCamera(frame);
    const auto inQueue = [queue](const RenderObject& o) { return o.queue == queue; };
    // The pipeline's depth_prepass: the opaque queue's depth first, then its colour where the depth is equal.
    const bool prepass = mPipeline.depthPrepass && queue == describe::Queue::Opaque && !pass.depthOnly && target->depth;
    if (prepass) {
        PassCounters early{counters.pass + " (depth pre-pass)"};
        mDrawer.setPassDepth(0, 1.0f);
        // Tessellated objects stay out: their depth-only variants did not reproduce the colour pass's depth
        // everywhere (a few pixels at the temple's horizon; tests/gl/light_clusters_test.cpp), so they are
        // only tested against the others' depth.
        const auto flat = [queue](const RenderObject& o) { return o.queue == queue && !o.mesh->patches; };
        mDrawer.drawObjects(describe::PassKind::Shadow, flat, &frame.viewProjection, early, order);
        mCounters.push_back(std::move(early));
    }
    GLenum depthFunc = prepass ? GL_LEQUAL : 0;
    if (pass.depthTest) depthFunc = effect::rasterState(describe::RenderState{.depthTest = *pass.depthTest}).depthFunc;
    mDrawer.setPassDepth(depthFunc, pass.depthOnly ? 1.0f : 0.0f);
    if (gbuffer && !pass.depthOnly) {
        drawWithGbuffer(pass, *gbuffer, allBuffers, frame, counters, order, settings.wireframe);
    } else {
        // A depth-only pass draws each object's depth-only (shadow) variant from the camera.
        mDrawer.drawObjects(pass.depthOnly ? describe::PassKind::Shadow : describe::PassKind::Forward, inQueue, &frame.viewProjection, counters, order,
                            settings.wireframe && !pass.depthOnly);
    }
    mDrawer.setPassDepth(0, 0.0f);
    mCounters.push_back(std::move(counters));
}

void Renderer::runCopyPass(const PassDesc& pass) {
    RenderTarget* from = mTargets.find(pass.from);
    RenderTarget* to = mTargets.find(pass.target);
    if (!from || !to || from->width != to->width || from->height != to->height) return;
    from->resolve();
    GLbitfield mask = 0;
    if (from->color && to->color) mask |= GL_COLOR_BUFFER_BIT;
    if (from->depth && to->depth) mask |= GL_DEPTH_BUFFER_BIT;
    if (!mask) return;
    from->framebuffer.blitTo(to->framebuffer.id(), from->width, from->height, to->width, to->height, mask, GL_NEAREST);
    if (to->depth) setSceneDepth(&to->depth);
}

bool Renderer::usesCompute(const PassDesc& pass) const {
    return pass.form == PassDesc::Form::Compute || (pass.form == PassDesc::Form::Default && mPipeline.computeByDefault);
}

void Renderer::runPostPass(const PassDesc& pass, std::size_t index, const FrameSettings& settings) {
    effect::Material* material = mPostMaterials[index];
    RenderTarget* target = mTargets.find(pass.target);
    if (!material || !target) return;
    // A pass that reads a G-buffer no scene pass drew this frame (its switch off, a multisampled target): the scene
    // was lit forward, and the pass has nothing to do.
    if (readsUndrawnGbuffer(pass)) return;
    if (!pass.enabledIf.empty() && !mPipeline.switchOn(pass.enabledIf)) {
        // Disabled: hand the bypass input through unchanged so later passes still read a complete chain.
        for (const auto& [param, reference] : pass.inputs)
            if (param == pass.bypass)
                if (RenderTarget* from = mTargets.find(reference.substr(0, reference.find('.'))); from && from->color && target->samples == 1) {
                    from->resolve();
                    from->framebuffer.blitTo(target->framebuffer.id(), from->width, from->height, target->width, target->height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
                }
        return;
    }
    // A compute pass writes the target's texture as an image, which a multisampled target only gets by resolve:
    // a pass over one (the sky) draws its fragment form into the samples.
    const bool compute = usesCompute(pass) && material->effect().hasVariant(describe::PassKind::Compute) && target->samples == 1;
    const effect::CompiledProgram* program = material->drawProgram(compute ? describe::PassKind::Compute : describe::PassKind::Forward);
    if (!program) return;
    FrameSettings sized = settings;
    sized.width = target->width;
    sized.height = target->height;
    mDrawer.setFrameBlock(cameraFrame(sized));
    mState.useProgram(program->program.id());
    material->bind(mState);
    for (const auto& [param, reference] : pass.inputs) {
        const gl::Texture* texture = mTargets.texture(reference);
        for (const effect::ParameterSlot& slot : material->effect().slots())
            if (slot.name == param && slot.textureUnit >= 0 && texture) {
                mState.bindTexture(slot.textureUnit, texture->id());
                mState.bindSampler(slot.textureUnit, mLibrary.textures().sampler({describe::Filter::Linear, describe::Wrap::Clamp, 1.0f}).id());
            }
    }
    bindEngineTextures(*program, mEngineTextures, mState);
    if (compute) {
        // The output image is image unit 0; work groups of 8x8 (shaders/include/tessera/post_compute.glsl).
        program->setImageUnit("tessera_output", 0);
        mState.bindImage(0, target->color.id(), GL_WRITE_ONLY, target->color.internalFormat());
        mState.dispatch(static_cast<GLuint>((target->width + 7) / 8), static_cast<GLuint>((target->height + 7) / 8), 1);
        // Later passes sample what this one wrote, or blit it.
        mState.memoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
        return;
    }
    mState.bindFramebuffer(target->drawInto().id());
    mState.viewport(0, 0, target->width, target->height);
    mState.apply(program->raster);
    mState.bindVertexArray(mEmptyVertexArray.id());
    mState.drawArrays(GL_TRIANGLES, 3);
}

// Parameters bound to the camera (`bind: camera.*` in their effect): what is in focus is the camera's target
// unless the scene sets a distance; the lens's circle of confusion (0 with a focus range: the linear model).
// Written only when it changed.
void Renderer::bindCameraValues() {
    for (effect::Material* m : mPostMaterials) {
        if (!m) continue;
        for (const describe::ParameterDesc& p : m->effect().desc().parameters) {
            float value = 0.0f;
            if (p.bind == describe::EngineBinding::CameraFocusDistance) value = mScene.camera.focus();
            else if (p.bind == describe::EngineBinding::CameraFocusRange && mScene.camera.focusRange > 0.0f) value = mScene.camera.focusRange;
            else if (p.bind == describe::EngineBinding::CameraCocScale) value = mScene.camera.cocScale();
            else continue;
            if (m->value(p.name) != std::vector<float>{value}) m->set(p.name, {value});
        }
    }
}

void Renderer::render(const FrameSettings& settings) {
    gl::DebugGroup frameGroup("frame");
    mTargets.resize(mPipeline, settings.width, settings.height, mLibrary.capabilities().maxSamples);
    // Levels of detail by the main view's pixels per radian (every view of the frame chooses as the camera does).
    mWorld.lodPixelError = mPipeline.lodPixelError;
    mWorld.lodPixelScale = mScene.camera.orthographic
                               ? 0.0f
                               : static_cast<float>(settings.height) / (2.0f * std::tan(glm::radians(mScene.camera.fovDegrees) * 0.5f));
    mFrameTime = settings.time;
    poseModels(settings.time);
    // Object blocks: only those whose transform changed since the last frame are written.
    mWorld.beginFrame();
    mWorld.update(mObjects);
    mCounters.clear();
    mTimings.clear();
    mGbufferDrawn.clear();
    // The environment follows its sun: an edit of either rebuilds it here (a failure is reported once). A
    // build shows in the timings as its own entry.
    const int builds = mEnvironment.builds();
    if (settings.timing == TimingMode::Finish) gl::finish();
    const auto environmentStart = std::chrono::steady_clock::now();
    if (Diagnostics d = mEnvironment.update(mScene, mLibrary, mState); d.hasErrors()) mLogger.error(d.str());
    if (!mEnvironment.dfgLut() && readsDfgTable())
        if (Diagnostics d = mEnvironment.prepare(mLibrary, mState, true); d.hasErrors()) mLogger.error(d.str());
    if (mEnvironment.builds() != builds) {
        if (settings.timing == TimingMode::Finish) gl::finish();
        mTimings.push_back({"environment build", millisecondsSince(environmentStart), -1.0});
    }
    if (settings.timing == TimingMode::Finish) gl::finish();
    const auto lightsStart = std::chrono::steady_clock::now();
    uploadLights(settings, true);
    if (settings.timing == TimingMode::Finish) gl::finish();
    if (settings.timing != TimingMode::Off) mTimings.push_back({mClustered ? "light clusters" : "lights", millisecondsSince(lightsStart), -1.0});
    setSceneDepth(nullptr);
    bindCameraValues();
    if (settings.timing == TimingMode::Queries) mTimers.beginFrame(mPipeline.passes.size());
    for (std::size_t i = 0; i < mPipeline.passes.size(); ++i) {
        const PassDesc& pass = mPipeline.passes[i];
        const std::string name = pass.name.empty() ? std::string(enumName(pass.type)) + " " + std::to_string(i) : pass.name;
        gl::DebugGroup group(name);
        if (settings.timing == TimingMode::Finish) gl::finish();
        if (settings.timing == TimingMode::Queries) mTimers.begin(i);
        const auto start = std::chrono::steady_clock::now();
        switch (pass.type) {
            case PassType::Shadows: {
                mDrawer.setCamera(cameraFrame(settings));
                mShadows->assignBudget(mScene, mDrawer.camera());
                mShadowStats = mShadows->render(mDrawer, mObjects, mScene, settings.time);
                mCounters.insert(mCounters.end(), mShadowStats.passes.begin(), mShadowStats.passes.end());
                mDrawer.setShadowSlopeBias(0.0f);
                uploadLights(settings, false);  // the maps' matrices; the clusters stay as assigned
                break;
            }
            case PassType::Scene: runScenePass(pass, i, settings); break;
            case PassType::Post: runPostPass(pass, i, settings); break;
            case PassType::Copy: runCopyPass(pass); break;
            case PassType::Ui:
                if (settings.ui) {
                    if (RenderTarget* t = mTargets.find(pass.target.empty() ? mPipeline.output : pass.target)) {
                        mState.bindFramebuffer(t->framebuffer.id());
                        mState.viewport(0, 0, t->width, t->height);
                    }
                    settings.ui();
                    mState.invalidate();  // ImGui's backend changed state behind our back
                }
                break;
        }
        if (settings.timing == TimingMode::Finish) gl::finish();
        PassTiming timing{name, millisecondsSince(start), -1.0};
        if (settings.timing == TimingMode::Queries) {
            mTimers.end(i);
            timing.gpuMs = mTimers.milliseconds(i);
        }
        mTimings.push_back(timing);
    }
    mWorld.endFrame();
}

std::vector<float> Renderer::readTargetFloat(const std::string& target, int& width, int& height) {
    const gl::Texture* texture = mTargets.texture(target);
    if (!texture) return {};
    width = texture->width();
    height = texture->height();
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    std::vector<float> pixels(row * static_cast<std::size_t>(height)), flipped(pixels.size());
    texture->read(GL_RGBA, GL_FLOAT, pixels.size() * sizeof(float), pixels.data());
    asset::flipRows(pixels.data(), flipped.data(), row * sizeof(float), height);
    return flipped;
}

const gl::Texture* Renderer::outputTexture() { return mTargets.texture(mPipeline.output); }

asset::ImageData Renderer::readOutput() {
    asset::ImageData image;
    const gl::Texture* texture = outputTexture();
    if (!texture) return image;
    image.width = texture->width();
    image.height = texture->height();
    image.channels = 4;
    image.type = asset::PixelType::U8;
    std::vector<std::uint8_t> pixels(image.byteSize());
    texture->read(GL_RGBA, GL_UNSIGNED_BYTE, pixels.size(), pixels.data());
    image.bytes.resize(pixels.size());
    asset::flipRows(pixels.data(), image.bytes.data(), static_cast<std::size_t>(image.width) * 4, image.height);
    return image;
}

}  // namespace tessera::render
