#include "tessera/render/environment.hpp"

namespace tessera::render {

std::array<glm::vec3, 9> irradianceShOfUniform(const glm::vec3& radiance) {
    // A constant has only the band-0 term; convolved with the cosine lobe it is pi * radiance, and
    // Y_00 = 1 / (2 sqrt(pi)).
    std::array<glm::vec3, 9> sh{};
    sh[0] = radiance * (3.14159265358979f / 0.282094792f);
    return sh;
}

Diagnostics EnvironmentLighting::prepare(effect::Library& library, gl::StateTracker& state, bool needed) {
    Diagnostics d;
    if (!needed || mDfgLut) return d;
    auto material = library.passMaterial("engine#dfg_lut", kDfgLutEffect, {}, "rg16f");
    if (!material) return material.diagnostics();
    const effect::CompiledProgram* program = (*material)->drawProgram(describe::PassKind::Compute);
    if (!program) {
        d.error({kDfgLutEffect}, "the DFG table's compute program did not build");
        return d;
    }
    mDfgLut = gl::Texture("dfg table", GL_TEXTURE_2D, GL_RG16F, kDfgLutSize, kDfgLutSize, 1);
    state.useProgram(program->program.id());
    if (const effect::UniformInfo* out = program->interface.uniform("tessera_output"); out && out->location >= 0)
        program->program.setUniform(out->location, 0);
    state.bindImage(0, mDfgLut.id(), GL_WRITE_ONLY, GL_RG16F);
    state.dispatch(kDfgLutSize / 8, kDfgLutSize / 8, 1);
    state.memoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
    return d;
}

void EnvironmentLighting::fill(const describe::Environment& environment, LightsBlock& block) {
    if (!environment.present) return;
    const glm::vec3 radiance = environment.color * environment.intensity;
    block.environment = glm::vec4(radiance, 1.0f);
    const auto sh = irradianceShOfUniform(radiance);
    for (std::size_t i = 0; i < sh.size(); ++i) block.environmentSH[i] = glm::vec4(sh[i], 0.0f);
}

void EnvironmentLighting::bind(const effect::CompiledProgram& program, gl::StateTracker& state, const gl::Sampler& linearClamp) const {
    const int unit = program.engineUnit("tessera_dfgLut");
    if (unit < 0 || !mDfgLut) return;
    state.bindTexture(unit, mDfgLut.id());
    state.bindSampler(unit, linearClamp.id());
}

}  // namespace tessera::render
