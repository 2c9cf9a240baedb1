#pragma once
// The scene's lights, edited in place: type, colour, power, position / direction, attenuation, range, cone,
// shadow on/off. Turning a shadow on or off, or changing a light's type, re-allocates the shadow maps.
#include <utility>

#include "tessera/render/renderer.hpp"

namespace tessera::ui {

// One light's widgets. Returns {changed, the shadow maps must be laid out again}. `convertedBias`: the depth
// bias in metres the renderer made of an old `bias` (what "use depth bias in metres" sets).
std::pair<bool, bool> editLight(describe::Light& light, float convertedBias);
// The depth bias in metres the renderer uses for light `index` (its shadow slot's), else the light's own.
float convertedDepthBias(render::Renderer& renderer, std::size_t index);

}  // namespace tessera::ui
