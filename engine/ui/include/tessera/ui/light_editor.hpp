#pragma once
// The scene's lights, edited in place: type, colour, power, position / direction, attenuation, range, cone,
// shadow on/off. Whether an edit needs the shadow maps laid out again is the renderer's to say
// (RenderScene::setLight, render/shadow_layout.hpp), not the panel's.
#include "tessera/render/renderer.hpp"

namespace tessera::ui {

// One light's widgets. Returns whether the light changed. `convertedBias`: the depth
// bias in metres the renderer made of an old `bias` (what "use depth bias in metres" sets).
bool editLight(describe::Light& light, float convertedBias);
// The depth bias in metres the renderer uses for light `index` (its shadow slot's), else the light's own.
float convertedDepthBias(const render::Renderer& renderer, std::size_t index);

}  // namespace tessera::ui
