#include "tessera/render/engine_textures.hpp"

#include "tessera/render/environment.hpp"

namespace tessera::render {

void bindEngineTextures(const effect::CompiledProgram& program, const EngineTextures& t, gl::StateTracker& state) {
    auto bind = [&](const char* name, const gl::Texture* texture, const gl::Sampler* sampler) {
        const int unit = program.engineUnit(name);
        if (unit < 0 || !texture) return;
        state.bindTexture(unit, texture->id());
        state.bindSampler(unit, sampler ? sampler->id() : 0);  // 0: the texture's own (the shadow maps' compare mode)
    };
    bind("tessera_shadow2D", t.shadow2D, nullptr);
    bind("tessera_sceneDepth", t.sceneDepth, t.nearestClamp);
    bind("tessera_sceneColor", t.sceneColor, t.trilinearClamp);
    bind("tessera_shadowCube", t.shadowCube, nullptr);
    if (t.environment && t.linearClamp && t.trilinearClamp) t.environment->bind(program, state, *t.linearClamp, *t.trilinearClamp);
}

}  // namespace tessera::render
