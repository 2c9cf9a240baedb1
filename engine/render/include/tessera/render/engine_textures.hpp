#pragma once
// The engine's textures a draw may read (shadow maps, the opaque scene's depth and colour, the environment's tables), handed
// down to whoever draws as data: the frame fills it, the scene drawer and the post passes bind from it. No drawer
// calls back into the frame that owns the textures.
#include "tessera/effect/program.hpp"
#include "tessera/gl/objects.hpp"
#include "tessera/gl/render_state.hpp"

namespace tessera::render {

class EnvironmentLighting;

struct EngineTextures {
    const gl::Texture* shadow2D = nullptr;      // `tessera_shadow2D`: every 2D shadow map (array), compared in the shader
    const gl::Texture* shadowCube = nullptr;    // `tessera_shadowCube`: every cube shadow map (cube array)
    const gl::Texture* sceneDepth = nullptr;    // `tessera_sceneDepth`: the opaque scene's depth this frame, else the far plane
    const gl::Texture* sceneColor = nullptr;    // `tessera_sceneColor`: the opaque scene's colour with mips (a copy pass), else black
    const gl::Sampler* nearestClamp = nullptr;  // for the scene depth
    const EnvironmentLighting* environment = nullptr;  // `tessera_dfgLut`, `tessera_environmentMap`
    const gl::Sampler* linearClamp = nullptr;
    const gl::Sampler* trilinearClamp = nullptr;
};

// Binds those of `textures` that `program` reads, at the units its reflection gave them.
void bindEngineTextures(const effect::CompiledProgram& program, const EngineTextures& textures, gl::StateTracker& state);

}  // namespace tessera::render
