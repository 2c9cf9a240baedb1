// FrameRenderer: one frame of a RenderScene through the pipeline's passes. The pass executors are in scene_pass.cpp
// and post_pass.cpp, picking in frame_pick.cpp; this file runs them in order, uploads the frame's lights, applies
// quality presets and reads the output back.
#include "tessera/render/frame_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "frame_passes.hpp"
#include "tessera/core/clock.hpp"
#include "tessera/gl/loader.hpp"
#include "tessera/render/method_choice.hpp"
#include "tessera/render/render_scene.hpp"

namespace tessera::render {

using namespace describe;  // the descriptions this module draws from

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

namespace {
float halton(int index, int base) {
    float f = 1.0f, r = 0.0f;
    for (int i = index; i > 0; i /= base) {
        f /= static_cast<float>(base);
        r += f * static_cast<float>(i % base);
    }
    return r;
}
}  // namespace

glm::vec2 jitterOffset(int index) {
    const int i = index % kJitterSamples + 1;  // index 0 of the sequence is (0, 0) for every base
    return {halton(i, 2) - 0.5f, halton(i, 3) - 0.5f};
}

FrameBlock cameraFrame(const describe::Camera& camera, int width, int height, float time, const TemporalState* temporal) {
    FrameBlock f;
    const float aspect = static_cast<float>(width) / static_cast<float>(std::max(1, height));
    f.view = camera.view();
    f.projection = camera.projection(aspect);
    f.previousViewProjection = temporal ? temporal->previousViewProjection : f.projection * f.view;
    // Unjittered: tessellation factors (and the shadow caches keyed on them) stay the same from frame to frame.
    f.cameraViewProjection = f.projection * f.view;
    if (temporal) {
        // The offset is added in clip space (x += jitter.x * w), which moves perspective and orthographic views alike.
        glm::mat4 shift(1.0f);
        shift[3][0] = temporal->jitter.x;
        shift[3][1] = temporal->jitter.y;
        f.projection = shift * f.projection;
        f.temporal = glm::vec4(temporal->jitter, static_cast<float>(temporal->historyFrames), 0.0f);
    }
    f.viewProjection = f.projection * f.view;
    f.inverseViewProjection = glm::inverse(f.viewProjection);
    f.cameraPosition = glm::vec4(camera.position, time);
    f.viewport = {static_cast<float>(width), static_cast<float>(height), 1.0f / static_cast<float>(width), 1.0f / static_cast<float>(std::max(1, height))};
    f.cameraViewport = f.viewport;
    f.clip = {camera.nearPlane, camera.farPlane, 0.0f, 0.0f};
    return f;
}

FrameRenderer::FrameRenderer(effect::Library& library, gl::StateTracker& state, const Logger& logger) : mLibrary(library), mLogger(logger), mState(state) {}
FrameRenderer::~FrameRenderer() = default;

Result<std::unique_ptr<FrameRenderer>> FrameRenderer::create(effect::Library& library, gl::StateTracker& state, describe::PipelineDesc pipeline,
                                                             const Logger& logger) {
    std::unique_ptr<FrameRenderer> frame(new FrameRenderer(library, state, logger));
    Diagnostics d = frame->build(std::move(pipeline));
    if (d.hasErrors()) return d;
    return Result<std::unique_ptr<FrameRenderer>>(std::move(frame), std::move(d));
}

Diagnostics FrameRenderer::build(describe::PipelineDesc pipeline) {
    Diagnostics d;
    mPipeline = std::move(pipeline);
    mPostMaterials.assign(mPipeline.passes.size(), nullptr);
    mPassInputs.clear();
    for (const PassDesc& pass : mPipeline.passes)
        for (const auto& [param, reference] : pass.inputs) mPassInputs.insert(reference.substr(0, reference.find('.')));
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
    mEmptyVertexArray = gl::VertexArray("fullscreen triangle");
    mFarDepth = gl::Texture("far-plane depth", GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, 1, 1, 1);
    mFarDepth.clear(1.0f);
    mNoSceneColor = gl::Texture("no scene colour", GL_TEXTURE_2D, GL_RGBA16F, 1, 1, 1);
    mNoSceneColor.clear(0.0f);
    mEngineTextures.sceneColor = &mNoSceneColor;
    // The frame's own engine textures (the library's samplers keep their address); the scene's are set per frame.
    mEngineTextures.sceneDepth = &mFarDepth;
    mEngineTextures.nearestClamp = &mLibrary.textures().sampler({describe::Filter::Nearest, describe::Wrap::Clamp, 1.0f});
    mEngineTextures.linearClamp = &mLibrary.textures().sampler({describe::Filter::Linear, describe::Wrap::Clamp, 1.0f});
    mEngineTextures.trilinearClamp = &mLibrary.textures().sampler({describe::Filter::Trilinear, describe::Wrap::Clamp, 1.0f});
    const MethodChoice choice = chooseMethods(gl::queryDeviceInfo(), mLibrary.viewportLayerSupported());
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

bool FrameRenderer::setPostValue(const std::string& pass, const std::string& parameter, const std::vector<float>& values) {
    for (std::size_t i = 0; i < mPipeline.passes.size(); ++i)
        if (mPipeline.passes[i].name == pass && mPostMaterials[i]) return mPostMaterials[i]->set(parameter, values);
    return false;
}

void FrameRenderer::uploadLights(RenderScene& scene, const FrameSettings& settings, bool assign) {
    const describe::SceneDesc& desc = scene.desc();
    LightsBlock block;
    mLightData.assign(desc.lights.size(), LightData{});
    int directional = 0;
    for (std::size_t i = 0; i < desc.lights.size(); ++i) {
        const describe::Light& l = desc.lights[i];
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
    scene.shadows().describe(desc, mLightData, block);
    block.count = glm::ivec4(static_cast<int>(desc.lights.size()), directional, mClustered ? kLightingClustered : kLightingReference, 0);
    const FrameBlock camera = cameraFrame(desc.camera, settings.width, settings.height, settings.time);
    mClusters.describe(block, camera.view, camera.projection, desc.camera.nearPlane, desc.camera.farPlane);
    block.ambient = glm::vec4(desc.ambient, 0.0f);
    scene.environment().fill(block);
    if (const describe::Fog& fog = desc.environment.fog; desc.environment.present && fog.density > 0.0f) {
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

bool FrameRenderer::setClusterGrid(glm::ivec3 grid, int capacity) {
    if (Diagnostics d = mClusters.prepare(mLibrary, mState, grid, capacity); d.hasErrors()) mLogger.error(d.str());
    mWarnedOverflow = false;
    mClustered = mClustered && mClusters.ready();
    return mClusters.ready();
}

LightReport FrameRenderer::lightReport(const RenderScene& scene, bool wait) {
    LightReport r;
    r.lights = static_cast<int>(scene.desc().lights.size());
    for (const describe::Light& l : scene.desc().lights) r.directional += l.type == describe::LightType::Directional ? 1 : 0;
    r.clustered = mClustered;
    r.grid = mClusters.grid();
    if (mClustered) r.clusters = mClusters.stats(wait);
    r.shadowed = mShadowStats.shadowed;
    r.overBudget = mShadowStats.overBudget;
    r.budget = scene.shadows().budget();
    r.bytesUploaded = mLightBytes;
    return r;
}

const std::vector<PassCounters>& FrameRenderer::resolvedCounters(const RenderScene& scene) {
    scene.world().resolveGpuCounters(mCounters);
    return mCounters;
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

void FrameRenderer::setSceneColor(const gl::Texture* color) {
    mEngineTextures.sceneColor = color ? color : &mNoSceneColor;
    mDrawer.setEngineTextures(mEngineTextures);
}

void FrameRenderer::setSceneDepth(const gl::Texture* depth) {
    mEngineTextures.sceneDepth = depth ? depth : &mFarDepth;
    mDrawer.setEngineTextures(mEngineTextures);
}

// Parameters bound to the camera (`bind: camera.*` in their effect): what is in focus is the camera's target
// unless the scene sets a distance; the lens's circle of confusion (0 with a focus range: the linear model).
// Written only when it changed.
void FrameRenderer::bindCameraValues(const describe::Camera& camera) {
    for (effect::Material* m : mPostMaterials) {
        if (!m) continue;
        for (const describe::ParameterDesc& p : m->effect().desc().parameters) {
            float value = 0.0f;
            if (p.bind == describe::EngineBinding::CameraFocusDistance) value = camera.focus();
            else if (p.bind == describe::EngineBinding::CameraFocusRange && camera.focusRange > 0.0f) value = camera.focusRange;
            else if (p.bind == describe::EngineBinding::CameraCocScale) value = camera.cocScale();
            else continue;
            if (m->value(p.name) != std::vector<float>{value}) m->set(p.name, {value});
        }
    }
}

void FrameRenderer::runShadowPasses(RenderScene& scene, const FrameSettings& settings) {
    // Unjittered: the shadow maps and their caches follow the camera, not its sub-pixel jitter.
    mDrawer.setCamera(cameraFrame(scene.desc().camera, settings.width, settings.height, settings.time));
    ShadowMaps& shadows = *scene.mShadows;
    shadows.assignBudget(scene.desc(), mDrawer.camera());
    mShadowStats = shadows.render(mDrawer, scene.objects(), scene.desc(), settings.time);
    mCounters.insert(mCounters.end(), mShadowStats.passes.begin(), mShadowStats.passes.end());
    mDrawer.setShadowSlopeBias(0.0f);
    uploadLights(scene, settings, false);  // the maps' matrices; the clusters stay as assigned
}

void FrameRenderer::render(RenderScene& scene, const FrameSettings& settings) {
    gl::DebugGroup frameGroup("frame");
    const describe::Camera& camera = scene.desc().camera;
    mTargets.resize(mPipeline, settings.width, settings.height, mLibrary.capabilities().maxSamples);
    mTargets.clearAliases();
    mDrawer.setScene(scene.mWorld, scene.objects());
    // What draws bind besides their materials: the scene's shadow maps and environment (the samplers were set once).
    mEngineTextures.shadow2D = &scene.shadows().maps2D();
    mEngineTextures.shadowCube = &scene.shadows().mapsCube();
    mEngineTextures.environment = &scene.environment();
    // Levels of detail by the main view's pixels per radian (every view of the frame chooses as the camera does).
    const float lodPixelScale =
        camera.orthographic ? 0.0f
                            : static_cast<float>(settings.height) /
                                  (2.0f * std::tan(glm::radians(camera.fovYDegrees(static_cast<float>(settings.width) / static_cast<float>(std::max(1, settings.height)))) * 0.5f));
    mFrameTime = settings.time;
    scene.advance(settings.time, mPipeline.lodPixelError, lodPixelScale);
    mCounters.clear();
    mTimings.clear();
    mGbufferDrawn.clear();
    // An environment build shows in the timings as its own entry.
    if (settings.timing == TimingMode::Finish) gl::finish();
    const auto environmentStart = std::chrono::steady_clock::now();
    if (scene.updateEnvironment()) {
        if (settings.timing == TimingMode::Finish) gl::finish();
        mTimings.push_back({"environment build", millisecondsSince(environmentStart), -1.0});
    }
    if (settings.timing == TimingMode::Finish) gl::finish();
    const auto lightsStart = std::chrono::steady_clock::now();
    uploadLights(scene, settings, true);
    if (settings.timing == TimingMode::Finish) gl::finish();
    if (settings.timing != TimingMode::Off) mTimings.push_back({mClustered ? "light clusters" : "lights", millisecondsSince(lightsStart), -1.0});
    setSceneDepth(nullptr);
    setSceneColor(nullptr);
    bindCameraValues(camera);
    if (settings.timing == TimingMode::Queries) mTimers.beginFrame(mPipeline.passes.size());
    updateTemporal(camera, settings);
    PassContext context{mState, mDrawer, mTargets, mPipeline, camera, settings, mEngineTextures, mCounters, mTemporal, scene.objects(), mLogger, mReported};
    for (std::size_t i = 0; i < mPipeline.passes.size(); ++i) {
        const PassDesc& pass = mPipeline.passes[i];
        const std::string name = pass.name.empty() ? std::string(enumName(pass.type)) + " " + std::to_string(i) : pass.name;
        gl::DebugGroup group(name);
        if (settings.timing == TimingMode::Finish) gl::finish();
        if (settings.timing == TimingMode::Queries) mTimers.begin(i);
        const auto start = std::chrono::steady_clock::now();
        switch (pass.type) {
            case PassType::Shadows: runShadowPasses(scene, settings); break;
            case PassType::Scene:
                if (pass.enabledIf.empty() || mPipeline.switchOn(pass.enabledIf)) runScenePass(context, pass, mGbufferFramebuffers[i], mGbufferDrawn);
                break;
            case PassType::Post:
                // A pass that reads a G-buffer no scene pass drew this frame: the scene was lit forward, nothing to do.
                if (mPostMaterials[i] && !readsUndrawnGbuffer(mPipeline, pass, mGbufferDrawn)) runPostPass(context, pass, *mPostMaterials[i], mEmptyVertexArray);
                break;
            case PassType::Copy: {
                if (!pass.enabledIf.empty() && !mPipeline.switchOn(pass.enabledIf)) break;
                // A colour copy no pass reads as an input (the opaque scene transmission refracts, with its mips) only
                // while a shown object's program reads it.
                const RenderTarget* to = mTargets.find(pass.target);
                if (to && to->color && !to->depth && !mPassInputs.count(pass.target) && !scene.readsEngineTexture("tessera_sceneColor")) break;
                const CopyResult copied = runCopyPass(context, pass);
                if (copied.depth) setSceneDepth(copied.depth);
                if (copied.color) setSceneColor(copied.color);
                break;
            }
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
    scene.mWorld.endFrame();
    mTemporalLast = {mTemporalViewProjection, settings.width, settings.height, mTemporal.jitter != glm::vec2(0.0f)};
}

void FrameRenderer::updateTemporal(const describe::Camera& camera, const FrameSettings& settings) {
    const bool jittered = !mPipeline.jitterIf.empty() && mPipeline.switchOn(mPipeline.jitterIf);
    const glm::mat4 current = camera.projection(static_cast<float>(settings.width) / static_cast<float>(std::max(1, settings.height))) * camera.view();
    mTemporalViewProjection = current;  // what the next frame's history was drawn from
    // History is kept while the last frame was jittered at this size; anything else starts it again.
    const bool continues = jittered && mTemporalLast.jittered && mTemporalLast.width == settings.width && mTemporalLast.height == settings.height;
    mTemporal.historyFrames = continues ? mTemporal.historyFrames + 1 : 0;
    mTemporal.previousViewProjection = continues ? mTemporalLast.viewProjection : current;
    if (jittered) {
        const glm::vec2 pixels = jitterOffset(mJitterIndex++);
        mTemporal.jitter = {2.0f * pixels.x / static_cast<float>(std::max(1, settings.width)), 2.0f * pixels.y / static_cast<float>(std::max(1, settings.height))};
    } else {
        mTemporal.jitter = glm::vec2(0.0f);
        mJitterIndex = 0;
    }
}

Diagnostics FrameRenderer::setQuality(const RenderScene& scene, const std::string& name) {
    Diagnostics d;
    const describe::QualityPreset* preset = name == "high" ? nullptr : mPipeline.preset(name);
    if (name != "high" && !preset) {
        std::string known = "high";
        for (const describe::QualityPreset& q : mPipeline.quality) known += ", " + q.name;
        d.error({mPipeline.path}, "no quality preset '" + name + "' in " + mPipeline.path + " (it has: " + known + ")");
        return d;
    }
    // What the last preset changed goes back first: "high" is always the files' own settings.
    for (const auto& [switchName, on] : mQualitySwitches) mPipeline.setSwitch(switchName, on);
    auto setSamples = [&](const std::string& target, int count) {
        for (describe::TargetDesc& t : mPipeline.targets)
            if (t.name == target) t.samples = count;
    };
    for (const auto& [target, count] : mQualitySamples) setSamples(target, count);
    mQualitySamples.clear();
    if (mQualityLod) mPipeline.lodPixelError = *mQualityLod;
    mQualityLod.reset();
    for (const auto& [material, parameter, values] : mQualityValues) (void)material->set(parameter, values);
    mQualitySwitches.clear();
    mQualityValues.clear();
    mQuality = name;
    if (!preset) return d;
    for (const auto& [target, count] : preset->samples) {
        if (const describe::TargetDesc* t = mPipeline.target(target)) mQualitySamples.emplace_back(target, t->samples);
        setSamples(target, count);
    }
    if (preset->lodPixelError) {
        mQualityLod = mPipeline.lodPixelError;
        mPipeline.lodPixelError = *preset->lodPixelError;
    }
    for (const auto& [switchName, on] : preset->switches) {
        mQualitySwitches.emplace_back(switchName, mPipeline.switchOn(switchName));
        mPipeline.setSwitch(switchName, on);
    }
    std::vector<effect::Material*> materials;
    for (const RenderObject& r : scene.objects())
        if (std::find(materials.begin(), materials.end(), r.material) == materials.end()) materials.push_back(r.material);
    for (effect::Material* m : mPostMaterials)
        if (m && std::find(materials.begin(), materials.end(), m) == materials.end()) materials.push_back(m);
    for (const auto& [effectPath, values] : preset->effects)
        for (effect::Material* m : materials) {
            if (m->effect().path() != effectPath) continue;
            for (const describe::MaterialValue& v : values) {
                const std::vector<float> before = m->value(v.name);
                if (!before.empty() && m->set(v.name, v.values)) mQualityValues.emplace_back(m, v.name, before);
                else d.warning(v.pos, "quality preset '" + name + "': " + effectPath + " takes no value '" + v.name + "' of " + std::to_string(v.values.size()) + " number(s)");
            }
        }
    return d;
}

std::vector<float> FrameRenderer::readTargetFloat(const std::string& target, int& width, int& height) {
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

const gl::Texture* FrameRenderer::outputTexture() { return mTargets.texture(mPipeline.output); }

asset::ImageData FrameRenderer::readOutput() {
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
