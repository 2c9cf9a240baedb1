#include "tessera/render/environment.hpp"

#include <cmath>

#include "tessera/asset/hdr_image.hpp"
#include "tessera/core/clock.hpp"
#include "tessera/gl/loader.hpp"

namespace tessera::render {

namespace {
constexpr float kPi = 3.14159265358979f;
// The sun's disc drawn in the background: a little wider than the real 0.27 degrees so it covers pixels.
constexpr float kSunDiscRadiusDegrees = 0.4f;
// The SH projection reads a source level of at most this many texels a side (6 x 32 x 32 directions).
constexpr int kShFaceSize = 32;
constexpr int kMaxPrefilterSamples = 4096;

int levelsFor(int size) {
    int levels = 1;
    while ((size >> levels) > 0) ++levels;
    return levels;
}

struct EngineProgram {
    effect::Material* material = nullptr;
    const effect::CompiledProgram* program = nullptr;
};

Result<EngineProgram> engineProgram(effect::Library& library, const char* effectPath, const char* key, const char* imageFormat) {
    auto material = library.passMaterial(key, effectPath, {}, imageFormat);
    if (!material) return std::move(material.diagnostics());
    const effect::CompiledProgram* program = (*material)->drawProgram(describe::PassKind::Compute);
    if (!program) return Result<EngineProgram>::failure(SourcePos{effectPath}, "the environment's compute program did not build");
    return EngineProgram{*material, program};
}
}  // namespace

std::array<glm::vec3, 9> irradianceFromRadianceSh(const std::array<glm::vec3, 9>& radiance) {
    static constexpr float kBand[9] = {kPi, 2.0f * kPi / 3.0f, 2.0f * kPi / 3.0f, 2.0f * kPi / 3.0f, kPi / 4.0f, kPi / 4.0f, kPi / 4.0f, kPi / 4.0f, kPi / 4.0f};
    std::array<glm::vec3, 9> out{};
    for (std::size_t i = 0; i < 9; ++i) out[i] = radiance[i] * kBand[i];
    return out;
}

std::array<glm::vec3, 9> irradianceShOfUniform(const glm::vec3& radiance) {
    // A constant has only the band-0 term, radiance * 2 sqrt(pi) (Y_00 = 1 / (2 sqrt(pi))); convolved, pi times that.
    std::array<glm::vec3, 9> sh{};
    sh[0] = radiance * (2.0f * std::sqrt(kPi));
    return irradianceFromRadianceSh(sh);
}

Diagnostics EnvironmentLighting::prepare(effect::Library& library, gl::StateTracker& state, bool needed) {
    if (!needed || mDfgLut) return {};
    auto engine = engineProgram(library, kDfgLutEffect, "engine#dfg_lut", "rgba16f");
    if (!engine) return engine.diagnostics();
    mDfgLut = gl::Texture("dfg table", GL_TEXTURE_2D, GL_RGBA16F, kDfgLutSize, kDfgLutSize, 1);
    state.useProgram(engine->program->program.id());
    engine->program->setImageUnit("tessera_output", 0);
    state.bindImage(0, mDfgLut.id(), GL_WRITE_ONLY, GL_RGBA16F);
    state.dispatch(kDfgLutSize / 8, kDfgLutSize / 8, 1);
    state.memoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
    return {};
}

Diagnostics EnvironmentLighting::update(const describe::SceneDesc& scene, effect::Library& library, gl::StateTracker& state) {
    const describe::Environment& env = scene.environment;
    if (!env.present) {
        mPresent = false;
        return {};
    }
    Inputs in;
    in.source = env.source;
    in.radiance = env.color * env.intensity;
    in.size = env.size;
    in.samples = settings.samples;
    in.lodBias = settings.lodBias;
    if (env.source == describe::EnvironmentSource::Sky) {
        in.turbidity = env.sky.turbidity;
        in.ground = env.sky.ground;
        in.sun = scene.sunDirection();
    }
    if (env.source == describe::EnvironmentSource::Image) {
        in.image = env.image;
        in.rotation = env.rotationDegrees;
    }
    // The disc follows the light's colour, which does not change the cube: kept current every call.
    mSunDirection = scene.sunDirection();
    const describe::Light* sun = scene.sun();
    mSunDisc = env.source == describe::EnvironmentSource::Sky && env.sky.sunDisc && sun;
    if (sun) {
        const float cosRadius = std::cos(kSunDiscRadiusDegrees * kPi / 180.0f);
        mSunRadiance = sun->color * sun->power / (2.0f * kPi * (1.0f - cosRadius));  // its irradiance spread over the disc
    }
    if ((mBuilt && *mBuilt == in) || (mFailed && *mFailed == in)) return {};
    Diagnostics d = build(in, scene, library, state);
    if (d.hasErrors()) {
        mFailed = in;  // not retried every frame; the last good build stays
        return d;
    }
    mBuilt = in;
    mFailed.reset();
    mPresent = true;
    return d;
}

Diagnostics EnvironmentLighting::dispatchSource(const Inputs& in, const describe::SceneDesc& scene, effect::Library& library, gl::StateTracker& state) {
    const auto groups = static_cast<GLuint>((in.size + 7) / 8);
    if (in.source == describe::EnvironmentSource::Sky) {
        auto engine = engineProgram(library, kEnvSkyEffect, "engine#env_sky", "rgba16f");
        if (!engine) return engine.diagnostics();
        engine->material->set("sunDirection", {in.sun.x, in.sun.y, in.sun.z});
        engine->material->set("turbidity", {in.turbidity});
        engine->material->set("groundAlbedo", {in.ground.x, in.ground.y, in.ground.z});
        engine->material->set("tint", {in.radiance.x, in.radiance.y, in.radiance.z});
        state.useProgram(engine->program->program.id());
        engine->material->bind(state);
        engine->program->setImageUnit("tessera_cube", 0);
        state.bindImage(0, mSource.id(), GL_WRITE_ONLY, GL_RGBA16F, 0, true);
        state.dispatch(groups, groups, 6);
        return {};
    }
    // An equirectangular image.
    // Decoded no finer than the level env_equirect.comp samples (4x the face size wide): the largest image in
    // 100 MiB instead of 1.5 GiB (#39 case 21), the same cube.
    auto image = asset::loadHdrImage(library.roots().resolve(in.image), 4 * in.size);
    if (!image) {
        Diagnostics d;
        for (const Diagnostic& diag : image.diagnostics().items())
            d.add({diag.severity, scene.environment.imagePos, "environment image '" + in.image + "': " + diag.message, {diag.pos}, {}});
        return d;
    }
    const int levels = levelsFor(std::max(image->width, image->height));
    mEquirect = gl::Texture("environment image", GL_TEXTURE_2D, GL_RGB32F, image->width, image->height, levels);
    mEquirect.upload(0, image->width, image->height, GL_RGB, GL_FLOAT, image->bytes.data());
    mEquirect.generateMipmaps();
    auto engine = engineProgram(library, kEnvEquirectEffect, "engine#env_equirect", "rgba16f");
    if (!engine) return engine.diagnostics();
    engine->material->set("rotation", {in.rotation * kPi / 180.0f});
    engine->material->set("tint", {in.radiance.x, in.radiance.y, in.radiance.z});
    state.useProgram(engine->program->program.id());
    engine->material->bind(state);
    if (const int unit = engine->program->engineUnit("tessera_equirect"); unit >= 0) {
        state.bindTexture(unit, mEquirect.id());
        state.bindSampler(unit, library.textures().sampler({describe::Filter::Trilinear, describe::Wrap::Repeat, 1.0f}).id());
    }
    engine->program->setImageUnit("tessera_cube", 0);
    state.bindImage(0, mSource.id(), GL_WRITE_ONLY, GL_RGBA16F, 0, true);
    state.dispatch(groups, groups, 6);
    return {};
}

Diagnostics EnvironmentLighting::build(const Inputs& in, const describe::SceneDesc& scene, effect::Library& library, gl::StateTracker& state) {
    const auto start = Clock::now();
    gl::DebugGroup group("environment build");
    if (!mSource || mSource.width() != in.size) {
        mSource = gl::Texture("environment source", GL_TEXTURE_CUBE_MAP, GL_RGBA16F, in.size, in.size, levelsFor(in.size));
        mPrefiltered = gl::Texture("environment prefiltered", GL_TEXTURE_CUBE_MAP, GL_RGBA16F, in.size, in.size, kEnvironmentLevels);
    }
    if (!mSheen) mSheen = gl::Texture("environment sheen", GL_TEXTURE_CUBE_MAP, GL_RGBA16F, kSheenCubeSize, kSheenCubeSize, kEnvironmentLevels);
    if (in.source == describe::EnvironmentSource::Uniform) {
        // Exact: every texel of every level is the colour, and so is every prefiltered lobe.
        const float rgba[4] = {in.radiance.x, in.radiance.y, in.radiance.z, 1.0f};
        mSource.clearColor(rgba);
        mPrefiltered.clearColor(rgba);
        mSheen.clearColor(rgba);
        mIrradianceSh = irradianceShOfUniform(in.radiance);
        mLastBuildMs = millisecondsSince(start);
        ++mBuilds;
        return {};
    }
    Diagnostics d = dispatchSource(in, scene, library, state);
    if (d.hasErrors()) return d;
    state.memoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    mSource.generateMipmaps();
    mPrefiltered.copyLevelFrom(mSource, 0, 0);

    const gl::Sampler& trilinear = library.textures().sampler({describe::Filter::Trilinear, describe::Wrap::Clamp, 1.0f});
    auto prefilter = engineProgram(library, kEnvPrefilterEffect, "engine#env_prefilter", "rgba16f");
    if (!prefilter) return prefilter.diagnostics();
    state.useProgram(prefilter->program->program.id());
    prefilter->program->setImageUnit("tessera_cube", 0);
    if (const int unit = prefilter->program->engineUnit("tessera_source"); unit >= 0) {
        state.bindTexture(unit, mSource.id());
        state.bindSampler(unit, trilinear.id());
    }
    prefilter->material->set("lodBias", {in.lodBias});
    // One level of `cube` (`size` texels a face) at perceptual roughness `roughness`, with `samples` per texel.
    auto prefilterLevel = [&](const gl::Texture& cube, int level, int size, float roughness, int samples) {
        prefilter->material->set("samples", {static_cast<float>(samples)});
        prefilter->material->set("roughness", {roughness});
        prefilter->material->bind(state);
        state.bindImage(0, cube.id(), GL_WRITE_ONLY, GL_RGBA16F, level, true);
        const auto groups = static_cast<GLuint>((size + 7) / 8);
        state.dispatch(groups, groups, 6);
    };
    for (int level = 1; level < kEnvironmentLevels; ++level)
        // Four times the samples per level (a quarter of the texels): each level costs the same, and the wide
        // lobes, where few samples leave visible noise, get thousands.
        prefilterLevel(mPrefiltered, level, std::max(1, in.size >> level), static_cast<float>(level) / static_cast<float>(kEnvironmentLevels - 1),
                       std::min(in.samples << (2 * (level - 1)), kMaxPrefilterSamples));
    // The sheen levels, every one filtered (a Charlie lobe of any roughness is wide).
    prefilter->material->set("charlie", {1.0f});
    for (int level = 0; level < kEnvironmentLevels; ++level)
        prefilterLevel(mSheen, level, std::max(1, kSheenCubeSize >> level),
                       std::max(static_cast<float>(level) / static_cast<float>(kEnvironmentLevels - 1), 0.07f), kSheenSamples);
    prefilter->material->set("charlie", {0.0f});

    // Irradiance: project a small level of the source, then convolve with the cosine lobe.
    auto sh = engineProgram(library, kEnvShEffect, "engine#env_sh", "rgba32f");
    if (!sh) return sh.diagnostics();
    if (!mShTexels) mShTexels = gl::Texture("environment SH", GL_TEXTURE_2D, GL_RGBA32F, 9, 1, 1);
    int level = 0;
    while ((in.size >> level) > kShFaceSize) ++level;
    sh->material->set("level", {static_cast<float>(level)});
    state.useProgram(sh->program->program.id());
    sh->material->bind(state);
    sh->program->setImageUnit("tessera_output", 0);
    if (const int unit = sh->program->engineUnit("tessera_source"); unit >= 0) {
        state.bindTexture(unit, mSource.id());
        state.bindSampler(unit, trilinear.id());
    }
    state.bindImage(0, mShTexels.id(), GL_WRITE_ONLY, GL_RGBA32F);
    state.dispatch(1, 1, 1);
    state.memoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
    float texels[9 * 4] = {};
    mShTexels.read(GL_RGBA, GL_FLOAT, sizeof texels, texels);  // waits for the whole build: the time below includes the GPU's
    std::array<glm::vec3, 9> radiance{};
    for (std::size_t i = 0; i < 9; ++i) radiance[i] = {texels[i * 4], texels[i * 4 + 1], texels[i * 4 + 2]};
    mIrradianceSh = irradianceFromRadianceSh(radiance);
    mLastBuildMs = millisecondsSince(start);
    ++mBuilds;
    return d;
}

void EnvironmentLighting::fill(LightsBlock& block) const {
    if (!mPresent) return;
    block.environment = glm::vec4(static_cast<float>(kEnvironmentLevels - 1), 0.0f, 0.0f, 1.0f);
    for (std::size_t i = 0; i < mIrradianceSh.size(); ++i) block.environmentSH[i] = glm::vec4(mIrradianceSh[i], 0.0f);
    block.sun = glm::vec4(mSunDirection, mSunDisc ? std::cos(kSunDiscRadiusDegrees * kPi / 180.0f) : 2.0f);
    block.sunRadiance = glm::vec4(mSunRadiance, 0.0f);
}

void EnvironmentLighting::bind(const effect::CompiledProgram& program, gl::StateTracker& state, const gl::Sampler& linearClamp,
                               const gl::Sampler& trilinear) const {
    if (const int unit = program.engineUnit("tessera_dfgLut"); unit >= 0 && mDfgLut) {
        state.bindTexture(unit, mDfgLut.id());
        state.bindSampler(unit, linearClamp.id());
    }
    if (const int unit = program.engineUnit("tessera_environmentMap"); unit >= 0 && mPrefiltered) {
        state.bindTexture(unit, mPrefiltered.id());
        state.bindSampler(unit, trilinear.id());
    }
    if (const int unit = program.engineUnit("tessera_environmentSheen"); unit >= 0 && mSheen) {
        state.bindTexture(unit, mSheen.id());
        state.bindSampler(unit, trilinear.id());
    }
}

}  // namespace tessera::render
