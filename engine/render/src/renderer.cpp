#include "tessera/render/renderer.hpp"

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
#include "tessera/scene/procedural.hpp"

namespace tessera::render {

using namespace describe;  // the descriptions this module builds from

namespace {
constexpr GLsizeiptr kObjectStride = 256;  // >= GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT on every driver we know

asset::Bounds transformBounds(const asset::Bounds& b, const glm::mat4& m) {
    asset::Bounds out{glm::vec3(1e30f), glm::vec3(-1e30f)};
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner{(i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z};
        const glm::vec3 p = glm::vec3(m * glm::vec4(corner, 1.0f));
        out.min = glm::min(out.min, p);
        out.max = glm::max(out.max, p);
    }
    return out;
}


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

    auto addObject = [&](const describe::Object& o, asset::MeshData mesh, effect::Material* material) {
        if (mesh.vertices.empty() || mesh.indices.empty()) {
            d.error(o.pos, "object '" + o.name + "' has an empty mesh");
            return;
        }
        const bool tessellated = material->effect().desc().tessellated();
        const bool patches = mesh.topology == asset::Topology::Patches;
        if (tessellated != patches) {
            d.error(o.mesh.pos, "object '" + o.name + "': " +
                                    (tessellated ? std::string("its effect is tessellated and needs a patch_grid mesh")
                                                 : std::string("a patch_grid mesh needs a tessellated effect (tess_control and tess_evaluation stages)")));
            return;
        }
        if (patches && mesh.patchVertices != material->effect().desc().patchVertices)
            d.error(o.mesh.pos, "object '" + o.name + "': mesh patches have " + std::to_string(mesh.patchVertices) +
                                    " control points but the effect expects " + std::to_string(material->effect().desc().patchVertices));
        mMeshes.push_back(std::make_unique<GpuMesh>(GpuMesh::upload(mesh, o.name)));
        RenderObject r;
        r.name = o.name;
        r.mesh = mMeshes.back().get();
        r.material = material;
        r.model = o.transform.matrix();
        r.worldBounds = transformBounds(r.mesh->bounds, r.model);
        r.queue = o.queue;
        r.castShadows = o.castShadows;
        r.animated = material->effect().desc().animated;
        r.slot = static_cast<int>(mObjects.size());
        mObjects.push_back(r);
    };

    mSceneFiles = {mLibrary.roots().resolve(scenePath), mLibrary.roots().resolve(mScene.pipeline)};
    if (mScene.environment.source == EnvironmentSource::Image) mSceneFiles.push_back(mLibrary.roots().resolve(mScene.environment.image));
    for (std::size_t i = 0; i < mScene.objects.size(); ++i) {
        const describe::Object& o = mScene.objects[i];
        if (o.model) {
            loadModel(i, d);
            continue;
        }
        auto material = mLibrary.material(o.material);
        d.append(material.diagnostics());
        if (!material) {
            d.add({Severity::Note, o.materialPos, "while loading material of object '" + o.name + "'", {}, {}});
            continue;
        }
        if (o.mesh.kind != describe::MeshKind::Model) {
            addObject(o, scene::makeMesh(o.mesh), *material);
            continue;
        }
        auto model = asset::importModel(mLibrary.roots().resolve(o.mesh.model));
        if (!model) {
            for (const Diagnostic& diag : model.diagnostics().items())
                d.add({diag.severity, o.mesh.pos, "cannot load model '" + o.mesh.model + "': " + diag.message, {diag.pos}, {}});
            continue;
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

    mFrameBuffer = gl::Buffer("frame block", sizeof(FrameBlock));
    mLightsBuffer = gl::Buffer("lights block", sizeof(LightsBlock));
    mObjectBuffer = gl::Buffer("object blocks", static_cast<std::size_t>(kObjectStride) * std::max<std::size_t>(1, mObjects.size()));
    mShadowBuffer = gl::Buffer("shadow block", sizeof(ShadowBlock));
    mEmptyVertexArray = gl::VertexArray("fullscreen triangle");
    d.append(mEnvironment.prepare(mLibrary, mState, readsDfgTable()));
    d.append(mEnvironment.update(mScene, mLibrary, mState));
    if (d.hasErrors()) return d;
    mFarDepth = gl::Texture("far-plane depth", GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, 1, 1, 1);
    mFarDepth.clear(1.0f);
    mShadows = std::make_unique<ShadowMaps>();
    mShadows->configure(mScene, mLibrary.viewportLayerSupported());
    const MethodChoice choice = chooseMethods(gl::queryDeviceInfo().renderer, mLibrary.viewportLayerSupported());
    mShadows->setDefaultCubeMethod(choice.cube);
    if (mPipeline.postFormAuto) mPipeline.computeByDefault = choice.computePost;
    mLogger.debug(choice.why);
    return d;
}

namespace {
// glTF's photometric units are the scene's: a point or spot light's intensity (candela) is its power at 1 m
// with inverse-square falloff, a directional light's (lux) its power. An infinite range ends where the light
// has fallen to 1/1000 of a unit.
describe::Light sceneLight(const asset::ModelLight& l, const std::string& prefix) {
    describe::Light out;
    out.name = prefix + l.name;
    out.type = l.type == asset::ModelLightType::Directional ? describe::LightType::Directional
               : l.type == asset::ModelLightType::Spot      ? describe::LightType::Spot
                                                             : describe::LightType::Point;
    out.color = l.color;
    out.power = l.intensity;
    out.attenuation = {0.0f, 0.0f, 1.0f};
    const float brightest = l.intensity * std::max({l.color.r, l.color.g, l.color.b});
    out.range = l.range > 0.0f ? l.range : std::clamp(std::sqrt(brightest * 1000.0f), 1.0f, 1000.0f);
    out.innerAngleDegrees = glm::degrees(l.innerCone) * 2.0f;  // the scene gives full cone angles
    out.outerAngleDegrees = std::max(glm::degrees(l.outerCone) * 2.0f, out.innerAngleDegrees + 0.01f);
    return out;
}

// A light or camera looks down its node's -Z.
glm::vec3 nodeForward(const glm::mat4& world) { return glm::normalize(glm::vec3(world * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f))); }
}  // namespace

void Renderer::loadModel(std::size_t objectIndex, Diagnostics& d) {
    const describe::Object& o = mScene.objects[objectIndex];
    const describe::ModelPlacement& placement = *o.model;
    auto imported = asset::importModel(mLibrary.roots().resolve(placement.file));
    if (!imported) {
        for (const Diagnostic& diag : imported.diagnostics().items())
            d.add({diag.severity, placement.pos, "cannot load model '" + placement.file + "': " + diag.message, {diag.pos}, {}});
        return;
    }
    for (const Diagnostic& diag : imported.diagnostics().items())
        d.add({diag.severity, diag.pos.known() ? diag.pos : placement.pos, diag.message, {}, {}});
    ModelInstance instance;
    instance.object = objectIndex;
    instance.data = std::make_shared<const asset::ModelData>(imported.take());
    const asset::ModelData& model = *instance.data;
    instance.pose = model.nodes;
    mSceneFiles.insert(mSceneFiles.end(), model.files.begin(), model.files.end());
    const int instanceIndex = static_cast<int>(mModels.size());

    // The animation: by name or index, "none" for the rest pose, the first one when not named.
    if (placement.animation.empty()) {
        instance.animation = model.animations.empty() ? -1 : 0;
    } else if (placement.animation != "none") {
        for (std::size_t a = 0; a < model.animations.size(); ++a)
            if (model.animations[a].name == placement.animation || std::to_string(a) == placement.animation) instance.animation = static_cast<int>(a);
        if (instance.animation < 0)
            d.error(placement.animationPos, "model '" + placement.file + "' has no animation '" + placement.animation + "' (it has " +
                                                std::to_string(model.animations.size()) + ")");
    }

    // Materials: the model's own on the PBR effect, or the scene's retune by material name.
    std::vector<std::string> names;
    for (const asset::ModelMaterial& m : model.pbrMaterials) names.push_back(m.name);
    for (const describe::MaterialOverride& retune : placement.materials)
        if (std::find(names.begin(), names.end(), retune.name) == names.end()) {
            std::string message = "model '" + placement.file + "' has no material '" + retune.name + "'";
            if (auto near = nearest(retune.name, names)) message += " (did you mean '" + *near + "'?)";
            d.error(retune.pos, message);
        }
    std::map<int, effect::Material*> materials;
    auto materialFor = [&](int index) -> effect::Material* {
        if (auto it = materials.find(index); it != materials.end()) return it->second;
        const describe::MaterialOverride* retune = nullptr;
        for (const describe::MaterialOverride& r : placement.materials)
            if (index >= 0 && static_cast<std::size_t>(index) < names.size() && r.name == names[static_cast<std::size_t>(index)]) retune = &r;
        const std::string key = model.path + "#gltf:" + o.name + ":" + std::to_string(index);
        auto made = mLibrary.gltfMaterial(key, model, index, retune);
        d.append(made.diagnostics());
        return materials[index] = made ? *made : nullptr;
    };

    // Meshes once each (nodes may share one), then a render object per mesh of each node.
    std::vector<const GpuMesh*> gpu(model.meshes.size(), nullptr);
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        if (model.meshes[m].indices.empty()) continue;
        mMeshes.push_back(std::make_unique<GpuMesh>(GpuMesh::upload(model.meshes[m], o.name + "/" + model.meshes[m].name)));
        gpu[m] = mMeshes.back().get();
    }
    for (std::size_t n = 0; n < model.nodes.size(); ++n)
        for (int m : model.nodes[n].meshes) {
            if (m < 0 || static_cast<std::size_t>(m) >= gpu.size() || !gpu[static_cast<std::size_t>(m)]) continue;
            const int materialIndex = model.meshMaterial[static_cast<std::size_t>(m)];
            effect::Material* material = materialFor(materialIndex);
            if (!material) continue;
            if (material->effect().desc().tessellated()) {
                d.error(placement.pos, "object '" + o.name + "': a model's material cannot use a tessellated effect");
                continue;
            }
            RenderObject r;
            r.name = o.name + "/" + (model.nodes[n].name.empty() ? "node " + std::to_string(n) : model.nodes[n].name);
            r.mesh = gpu[static_cast<std::size_t>(m)];
            r.material = material;
            const bool blend = materialIndex >= 0 && model.pbrMaterials[static_cast<std::size_t>(materialIndex)].alphaMode == asset::AlphaMode::Blend;
            r.queue = blend ? describe::Queue::Transparent : o.queue;
            r.castShadows = o.castShadows && !blend;
            r.animated = instance.animation >= 0 || material->effect().desc().animated;
            r.slot = static_cast<int>(mObjects.size());
            r.instance = instanceIndex;
            r.node = static_cast<int>(n);
            mObjects.push_back(r);
        }

    // KHR_lights_punctual joins the scene's lights (posed with the model below).
    if (placement.lights) {
        for (std::size_t l = 0; l < model.lights.size(); ++l) {
            if (mScene.lights.size() >= describe::kMaxLights) {
                d.warning(placement.pos, "model '" + placement.file + "' has " + std::to_string(model.lights.size()) + " lights; the scene holds " +
                                             std::to_string(describe::kMaxLights) + ", so " + std::to_string(model.lights.size() - l) + " are left out");
                break;
            }
            instance.lights.emplace_back(mScene.lights.size(), static_cast<int>(l));
            mScene.lights.push_back(sceneLight(model.lights[l], o.name + "/"));
            mScene.lights.back().pos = placement.pos;
        }
    }
    mModels.push_back(std::move(instance));
}

void Renderer::poseModels(float time) {
    for (ModelInstance& instance : mModels) {
        const asset::ModelData& model = *instance.data;
        if (instance.animation >= 0) asset::sampleAnimation(model.animations[static_cast<std::size_t>(instance.animation)], time, instance.pose);
        // The object's transform is read every frame: moving it (an inspector, an editor) moves the whole tree.
        const glm::mat4 placement = mScene.objects[instance.object].transform.matrix();
        const std::vector<glm::mat4> world = asset::worldTransforms(instance.pose);
        for (const auto& [light, index] : instance.lights) {
            const asset::ModelLight& l = model.lights[static_cast<std::size_t>(index)];
            const glm::mat4 m = placement * world[static_cast<std::size_t>(l.node)];
            mScene.lights[light].position = glm::vec3(m[3]);
            mScene.lights[light].direction = nodeForward(m);
        }
    }
    for (RenderObject& r : mObjects) {
        if (r.instance < 0) continue;
        const ModelInstance& instance = mModels[static_cast<std::size_t>(r.instance)];
        // Nodes are posed in order, parents first: each object's world is its chain's product.
        glm::mat4 world = mScene.objects[instance.object].transform.matrix();
        std::vector<int> chain;
        for (int n = r.node; n >= 0; n = instance.pose[static_cast<std::size_t>(n)].parent) chain.push_back(n);
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) world = world * instance.pose[static_cast<std::size_t>(*it)].local();
        r.model = world;
        r.worldBounds = transformBounds(r.mesh->bounds, world);
    }
}

void Renderer::viewModel(Diagnostics& d) {
    if (mModels.empty()) return;
    const ModelInstance& instance = mModels.front();
    const asset::ModelData& model = *instance.data;
    // The sun and sky stand in for lights the model does not bring.
    if (!instance.lights.empty()) {
        mScene.lights.erase(mScene.lights.begin());  // the viewer's sun, placed first
        for (ModelInstance& m : mModels)
            for (auto& [light, index] : m.lights) --light;
        mScene.environment.sky.sunDisc = false;
    }
    mPipeline.setSwitch("dof", false);  // a model viewer shows the whole model sharp
    poseModels(0.0f);
    asset::Bounds bounds{glm::vec3(1e30f), glm::vec3(-1e30f)};
    for (const RenderObject& r : mObjects) {
        bounds.min = glm::min(bounds.min, r.worldBounds.min);
        bounds.max = glm::max(bounds.max, r.worldBounds.max);
    }
    const glm::vec3 center = (bounds.min + bounds.max) * 0.5f;
    const float radius = std::max(1e-3f, glm::length(bounds.max - bounds.min) * 0.5f);
    describe::Camera& camera = mScene.camera;
    int index = mScene.modelView.camera;
    if (index < 0)
        for (std::size_t c = 0; c < model.cameras.size() && index < 0; ++c)
            if (model.cameras[c].node >= 0) index = static_cast<int>(c);
    if (mScene.modelView.cameraGiven && (index >= static_cast<int>(model.cameras.size()) || model.cameras[static_cast<std::size_t>(index)].node < 0)) {
        d.error(SourcePos{mScene.path}, "the model has no camera " + std::to_string(index) + " (it has " + std::to_string(model.cameras.size()) +
                                            " placed in its scene; cameras count from 0)");
        return;
    }
    if (index >= 0) {
        const asset::ModelCamera& c = model.cameras[static_cast<std::size_t>(index)];
        const glm::mat4 world = mScene.objects[instance.object].transform.matrix() * asset::worldTransforms(instance.pose)[static_cast<std::size_t>(c.node)];
        camera.position = glm::vec3(world[3]);
        const glm::vec3 forward = nodeForward(world);
        camera.target = camera.position + forward * std::max(glm::dot(center - camera.position, forward), radius * 0.1f);
        camera.up = glm::normalize(glm::vec3(world * glm::vec4(0.0f, 1.0f, 0.0f, 0.0f)));
        camera.orthographic = c.orthographic;
        camera.orthoHalfHeight = c.ymag;
        camera.fovDegrees = glm::degrees(c.yfov);
        camera.nearPlane = c.znear;
        camera.farPlane = c.zfar > 0.0f ? c.zfar : std::max(1000.0f, glm::length(center - camera.position) + radius * 4.0f);
        return;
    }
    // No camera: one in front, a little above and to the right, the whole bounding sphere in view.
    camera.fovDegrees = 45.0f;
    const float distance = radius / std::sin(glm::radians(camera.fovDegrees) * 0.5f) * 1.05f;
    camera.target = center;
    camera.position = center + glm::normalize(glm::vec3(0.3f, 0.25f, 1.0f)) * distance;
    camera.nearPlane = std::max(1e-4f, distance - radius * 1.5f) * 0.5f;
    camera.farPlane = distance + radius * 4.0f;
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

void Renderer::setFrameBlock(const FrameBlock& frame) {
    mFrameBuffer.update(0, sizeof frame, &frame);
    mState.bindUniformBuffer(effect::block::kFrame, mFrameBuffer.id(), 0, sizeof(FrameBlock));
}

void Renderer::setShadowBlock(const ShadowBlock& block) {
    mShadowBuffer.update(0, sizeof block, &block);
    mState.bindUniformBuffer(effect::block::kShadow, mShadowBuffer.id(), 0, sizeof(ShadowBlock));
}

void Renderer::uploadLights() {
    LightsBlock block;
    for (std::size_t i = 0; i < mScene.lights.size() && i < describe::kMaxLights; ++i) {
        const describe::Light& l = mScene.lights[i];
        LightData& out = block.lights[i];
        const float type = l.type == describe::LightType::Directional ? 0.0f : l.type == describe::LightType::Point ? 1.0f : 2.0f;
        out.positionType = glm::vec4(l.position, type);
        out.directionRange = glm::vec4(l.direction, l.range);
        out.colorPower = glm::vec4(l.color, l.power);
        out.attenuation = glm::vec4(l.attenuation, 0.0f);
        out.spot = {std::cos(glm::radians(l.innerAngleDegrees * 0.5f)), std::cos(glm::radians(l.outerAngleDegrees * 0.5f)), -1.0f, 0.0f};
    }
    mShadows->describe(mScene, block);
    block.count = glm::ivec4(static_cast<int>(std::min(mScene.lights.size(), describe::kMaxLights)), 0, 0, 0);
    block.ambient = glm::vec4(mScene.ambient, 0.0f);
    mEnvironment.fill(block);
    mLightsBuffer.update(0, sizeof block, &block);
    mState.bindUniformBuffer(effect::block::kLights, mLightsBuffer.id(), 0, sizeof(LightsBlock));
}

void Renderer::bindEngineTextures(const effect::CompiledProgram& program) {
    if (const int unit = program.engineUnit("tessera_shadow2D"); unit >= 0) {
        mState.bindTexture(unit, mShadows->maps2D().id());
        mState.bindSampler(unit, 0);
    }
    if (const int unit = program.engineUnit("tessera_sceneDepth"); unit >= 0) {
        mState.bindTexture(unit, mSceneDepth ? mSceneDepth->id() : mFarDepth.id());
        mState.bindSampler(unit, mLibrary.textures().sampler({describe::Filter::Nearest, describe::Wrap::Clamp, 1.0f}).id());
    }
    if (const int unit = program.engineUnit("tessera_shadowCube"); unit >= 0) {
        mState.bindTexture(unit, mShadows->mapsCube().id());
        mState.bindSampler(unit, 0);
    }
    mEnvironment.bind(program, mState, mLibrary.textures().sampler({describe::Filter::Linear, describe::Wrap::Clamp, 1.0f}),
                      mLibrary.textures().sampler({describe::Filter::Trilinear, describe::Wrap::Clamp, 1.0f}));
}

void Renderer::drawObject(const RenderObject& object, describe::PassKind pass, GLsizei instances, bool wireframe) {
    // Built at load or when a switch changed (never here): a failure was reported then.
    const effect::CompiledProgram* program = object.material->drawProgram(pass);
    if (!program) return;
    mState.useProgram(program->program.id());
    gl::RasterState rs = object.material->raster(*program, pass);
    rs.wireframe = wireframe && pass == describe::PassKind::Forward;
    if (pass != describe::PassKind::Forward && mShadowSlopeBias > 0.0f) {
        rs.polygonOffsetFactor = mShadowSlopeBias;
        rs.polygonOffsetUnits = 1.0f;
    }
    mState.apply(rs);
    object.material->bind(mState);
    bindEngineTextures(*program);
    mState.bindUniformBuffer(effect::block::kObject, mObjectBuffer.id(), object.slot * kObjectStride, sizeof(ObjectBlock));
    mState.bindVertexArray(object.mesh->vertexArray.id());
    GLenum mode = GL_TRIANGLES;
    if (object.mesh->patches) {
        mState.setPatchVertices(object.mesh->patchVertices);
        mode = GL_PATCHES;
    }
    mState.drawElements(mode, object.mesh->indexCount, instances);
}

void Renderer::runScenePass(const PassDesc& pass, const FrameSettings& settings) {
    RenderTarget* target = mTargets.find(pass.target);
    if (!target) return;
    mState.bindFramebuffer(target->framebuffer.id());
    mState.viewport(0, 0, target->width, target->height);
    if (pass.clearColor || pass.clearDepth) {
        // Clears obey the write masks: open them first.
        gl::RasterState open;
        open.colorWrite = true;
        open.depthWrite = true;
        mState.apply(open);
        if (pass.clearColor) target->framebuffer.clearColor(&pass.clearColor->x);
        if (pass.clearDepth && target->depth) target->framebuffer.clearDepth(1.0f);
    }
    FrameSettings sized = settings;
    sized.width = target->width;
    sized.height = target->height;
    setFrameBlock(cameraFrame(sized));
    std::vector<const RenderObject*> queue;
    for (const RenderObject& o : mObjects)
        if (o.queue == pass.queue) queue.push_back(&o);
    if (pass.queue == describe::Queue::Transparent) {
        const glm::vec3 eye = mScene.camera.position;
        auto distance = [&](const RenderObject* o) { return glm::length((o->worldBounds.min + o->worldBounds.max) * 0.5f - eye); };
        std::stable_sort(queue.begin(), queue.end(), [&](auto* a, auto* b) { return distance(a) > distance(b); });
    }
    for (const RenderObject* o : queue) drawObject(*o, describe::PassKind::Forward, 1, settings.wireframe);
}

void Renderer::runCopyPass(const PassDesc& pass) {
    RenderTarget* from = mTargets.find(pass.from);
    RenderTarget* to = mTargets.find(pass.target);
    if (!from || !to || from->width != to->width || from->height != to->height) return;
    GLbitfield mask = 0;
    if (from->color && to->color) mask |= GL_COLOR_BUFFER_BIT;
    if (from->depth && to->depth) mask |= GL_DEPTH_BUFFER_BIT;
    if (!mask) return;
    from->framebuffer.blitTo(to->framebuffer.id(), from->width, from->height, to->width, to->height, mask, GL_NEAREST);
    if (to->depth) mSceneDepth = &to->depth;
}

bool Renderer::usesCompute(const PassDesc& pass) const {
    return pass.form == PassDesc::Form::Compute || (pass.form == PassDesc::Form::Default && mPipeline.computeByDefault);
}

void Renderer::runPostPass(const PassDesc& pass, std::size_t index, const FrameSettings& settings) {
    effect::Material* material = mPostMaterials[index];
    RenderTarget* target = mTargets.find(pass.target);
    if (!material || !target) return;
    if (!pass.enabledIf.empty() && !mPipeline.switchOn(pass.enabledIf)) {
        // Disabled: hand the bypass input through unchanged so later passes still read a complete chain.
        for (const auto& [param, reference] : pass.inputs)
            if (param == pass.bypass)
                if (RenderTarget* from = mTargets.find(reference.substr(0, reference.find('.'))); from && from->color)
                    from->framebuffer.blitTo(target->framebuffer.id(), from->width, from->height, target->width, target->height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
        return;
    }
    const bool compute = usesCompute(pass) && material->effect().hasVariant(describe::PassKind::Compute);
    const effect::CompiledProgram* program = material->drawProgram(compute ? describe::PassKind::Compute : describe::PassKind::Forward);
    if (!program) return;
    FrameSettings sized = settings;
    sized.width = target->width;
    sized.height = target->height;
    setFrameBlock(cameraFrame(sized));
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
    bindEngineTextures(*program);
    if (compute) {
        // The output image is image unit 0; work groups of 8x8 (shaders/include/tessera/post_compute.glsl).
        program->setImageUnit("tessera_output", 0);
        mState.bindImage(0, target->color.id(), GL_WRITE_ONLY, target->color.internalFormat());
        mState.dispatch(static_cast<GLuint>((target->width + 7) / 8), static_cast<GLuint>((target->height + 7) / 8), 1);
        // Later passes sample what this one wrote, or blit it.
        mState.memoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
        return;
    }
    mState.bindFramebuffer(target->framebuffer.id());
    mState.viewport(0, 0, target->width, target->height);
    mState.apply(program->raster);
    mState.bindVertexArray(mEmptyVertexArray.id());
    mState.drawArrays(GL_TRIANGLES, 3);
}

// Parameters bound to the camera (`bind: camera.*` in their effect): what is in focus is the camera's target
// unless the scene sets a distance; a focus range of 0 keeps the pipeline's. Written only when it changed.
void Renderer::bindCameraValues() {
    for (effect::Material* m : mPostMaterials) {
        if (!m) continue;
        for (const describe::ParameterDesc& p : m->effect().desc().parameters) {
            float value = 0.0f;
            if (p.bind == describe::EngineBinding::CameraFocusDistance) value = mScene.camera.focus();
            else if (p.bind == describe::EngineBinding::CameraFocusRange && mScene.camera.focusRange > 0.0f) value = mScene.camera.focusRange;
            else continue;
            if (m->value(p.name) != std::vector<float>{value}) m->set(p.name, {value});
        }
    }
}

void Renderer::render(const FrameSettings& settings) {
    gl::DebugGroup frameGroup("frame");
    mTargets.resize(mPipeline, settings.width, settings.height);
    poseModels(settings.time);
    // Per-object blocks: written once per frame, bound by range per draw.
    std::vector<std::uint8_t> objects(static_cast<std::size_t>(kObjectStride) * std::max<std::size_t>(1, mObjects.size()));
    for (const RenderObject& o : mObjects) {
        ObjectBlock b{o.model, glm::inverseTranspose(o.model)};
        std::memcpy(objects.data() + static_cast<std::size_t>(o.slot) * kObjectStride, &b, sizeof b);
    }
    mObjectBuffer.update(0, objects.size(), objects.data());
    mTimings.clear();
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
    uploadLights();
    mSceneDepth = nullptr;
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
                mCameraFrame = cameraFrame(settings);
                mShadows->render(*this, mObjects, mScene, settings.time);
                mShadowSlopeBias = 0.0f;
                uploadLights();
                break;
            }
            case PassType::Scene: runScenePass(pass, settings); break;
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
