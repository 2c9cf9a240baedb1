#pragma once
// Light from every direction (the scene's `environment:`) and the tables image-based lighting needs: the
// irradiance as spherical harmonics in the light block, and the split-sum DFG table of the PBR material,
// built on the GPU (shaders/engine/dfg_lut.comp) when a program reads it.
#include <array>

#include <glm/glm.hpp>

#include "tessera/core/result.hpp"
#include "tessera/describe/scene_desc.hpp"
#include "tessera/effect/library.hpp"
#include "tessera/gl/objects.hpp"
#include "tessera/gl/render_state.hpp"
#include "tessera/render/blocks.hpp"

namespace tessera::render {

inline constexpr int kDfgLutSize = 64;
inline constexpr const char* kDfgLutEffect = "data/effects/engine/dfg_lut.effect.yaml";

// Irradiance SH (bands 0-2, real basis, cosine lobe convolved in) of a uniform environment of this radiance:
// E(n) = pi * radiance for every n.
[[nodiscard]] std::array<glm::vec3, 9> irradianceShOfUniform(const glm::vec3& radiance);

class EnvironmentLighting {
public:
    // Builds the DFG table once (the first time `needed`); problems of its compute program come back.
    [[nodiscard]] Diagnostics prepare(effect::Library& library, gl::StateTracker& state, bool needed);
    // The environment's part of the light block.
    static void fill(const describe::Environment& environment, LightsBlock& block);
    // Binds the table where `program` reads it (`tessera_dfgLut`).
    void bind(const effect::CompiledProgram& program, gl::StateTracker& state, const gl::Sampler& linearClamp) const;
    [[nodiscard]] const gl::Texture& dfgLut() const { return mDfgLut; }

private:
    gl::Texture mDfgLut;  // RG16F: x = A, y = B; u = N.V, v = perceptual roughness
};

}  // namespace tessera::render
