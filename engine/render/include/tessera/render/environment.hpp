#pragma once
// Light from every direction (the scene's `environment:`), built on the GPU: a source cube map (from the sky,
// an equirectangular .hdr image, or a uniform colour) with its box-filtered mips, a GGX-prefiltered copy with
// one level per perceptual roughness 0, .25, .5, .75, 1 (shaders/engine/env_prefilter.comp), the irradiance
// as spherical harmonics of bands 0-2 (env_sh.comp, convolved here with the cosine lobe), and the split-sum
// DFG table of the PBR material (dfg_lut.comp). Rebuilt whenever what it is made of changes: the environment
// block, or the sun the sky follows.
#include <array>
#include <optional>

#include <glm/glm.hpp>

#include "tessera/core/result.hpp"
#include "tessera/describe/scene_desc.hpp"
#include "tessera/effect/library.hpp"
#include "tessera/gl/objects.hpp"
#include "tessera/gl/render_state.hpp"
#include "tessera/render/blocks.hpp"

namespace tessera::render {

inline constexpr int kDfgLutSize = 64;
inline constexpr int kEnvironmentLevels = 5;  // prefiltered levels: perceptual roughness = level / 4
inline constexpr int kSheenCubeSize = 16;     // the Charlie-prefiltered cube (its lobe is broad: 16 texels a face suffice)
inline constexpr int kSheenSamples = 512;     // samples (drawn with the Charlie lobe's density) per texel of every sheen level
inline constexpr const char* kDfgLutEffect = "data/effects/engine/dfg_lut.effect.yaml";
inline constexpr const char* kEnvSkyEffect = "data/effects/engine/env_sky.effect.yaml";
inline constexpr const char* kEnvEquirectEffect = "data/effects/engine/env_equirect.effect.yaml";
inline constexpr const char* kEnvPrefilterEffect = "data/effects/engine/env_prefilter.effect.yaml";
inline constexpr const char* kEnvShEffect = "data/effects/engine/env_sh.effect.yaml";

// The cosine-lobe convolution of SH coefficients of radiance (bands 0-2): irradiance coefficients, so that
// E(n) = sum of c_i Y_i(n) (Ramamoorthi and Hanrahan 2001: pi, 2 pi / 3, pi / 4).
[[nodiscard]] std::array<glm::vec3, 9> irradianceFromRadianceSh(const std::array<glm::vec3, 9>& radiance);
// Irradiance SH of a uniform environment of this radiance: E(n) = pi * radiance for every n.
[[nodiscard]] std::array<glm::vec3, 9> irradianceShOfUniform(const glm::vec3& radiance);

struct EnvironmentSettings {
    int samples = 256;     // GGX samples per texel of the first prefiltered level; four times that per level after, up to 4096
    float lodBias = 0.0f;  // added to the PDF-based source level (more: smoother, blurrier)
};

class EnvironmentLighting {
public:
    // Builds the DFG table once (the first time `needed`); problems of its compute program come back.
    [[nodiscard]] Diagnostics prepare(effect::Library& library, gl::StateTracker& state, bool needed);
    // Builds the cube maps and irradiance of the scene's environment when they are missing or what they are
    // made of changed (cheap to call every frame). Errors (a broken .hdr) keep the last good build.
    [[nodiscard]] Diagnostics update(const describe::SceneDesc& scene, effect::Library& library, gl::StateTracker& state);
    // The environment's part of the light block.
    void fill(LightsBlock& block) const;
    // Binds the tables where `program` reads them (`tessera_dfgLut`, `tessera_environmentMap`).
    void bind(const effect::CompiledProgram& program, gl::StateTracker& state, const gl::Sampler& linearClamp, const gl::Sampler& trilinear) const;

    [[nodiscard]] const gl::Texture& dfgLut() const { return mDfgLut; }
    [[nodiscard]] const gl::Texture& source() const { return mSource; }
    [[nodiscard]] const gl::Texture& prefiltered() const { return mPrefiltered; }
    // KHR_materials_sheen's environment: kEnvironmentLevels levels of kSheenCubeSize, prefiltered with the Charlie lobe
    // at sheen roughness level / 4 (at least 0.07).
    [[nodiscard]] const gl::Texture& sheen() const { return mSheen; }
    [[nodiscard]] const std::array<glm::vec3, 9>& irradianceSh() const { return mIrradianceSh; }
    [[nodiscard]] double lastBuildMilliseconds() const { return mLastBuildMs; }
    [[nodiscard]] int builds() const { return mBuilds; }
    // Forgets the last build, so the next update() builds again (benchmarks).
    void invalidate() { mBuilt.reset(); }
    EnvironmentSettings settings;

private:
    struct Inputs {
        describe::EnvironmentSource source = describe::EnvironmentSource::Uniform;
        glm::vec3 radiance{0.0f};  // colour times intensity
        float rotation = 0.0f;
        std::string image;
        int size = 0;
        float turbidity = 0.0f;
        glm::vec3 ground{0.0f};
        glm::vec3 sun{0.0f};
        int samples = 0;
        float lodBias = 0.0f;
        bool operator==(const Inputs&) const = default;
    };
    [[nodiscard]] Diagnostics build(const Inputs& inputs, const describe::SceneDesc& scene, effect::Library& library, gl::StateTracker& state);
    [[nodiscard]] Diagnostics dispatchSource(const Inputs& inputs, const describe::SceneDesc& scene, effect::Library& library, gl::StateTracker& state);

    gl::Texture mDfgLut;       // RGBA16F: x = A, y = B, z = the sheen lobe's albedo (KHR_materials_sheen); u = N.V, v = perceptual roughness
    gl::Texture mSource;       // RGBA16F cube with box-filtered mips
    gl::Texture mPrefiltered;  // RGBA16F cube, kEnvironmentLevels levels
    gl::Texture mSheen;        // RGBA16F cube, kSheenCubeSize, kEnvironmentLevels levels (Charlie)
    gl::Texture mEquirect;     // the image source, RGB32F with mips
    gl::Texture mShTexels;     // 9x1 RGBA32F: radiance SH written by env_sh.comp
    std::optional<Inputs> mBuilt;
    std::optional<Inputs> mFailed;
    std::array<glm::vec3, 9> mIrradianceSh{};
    bool mPresent = false;
    glm::vec3 mSunDirection{0.0f, 1.0f, 0.0f};
    bool mSunDisc = false;
    glm::vec3 mSunRadiance{0.0f};
    double mLastBuildMs = 0.0;
    int mBuilds = 0;
};

}  // namespace tessera::render
