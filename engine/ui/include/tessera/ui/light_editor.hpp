#pragma once
// The scene's lights, edited in place: type, colour, power, position / direction, attenuation, range, cone,
// shadow on/off. Turning a shadow on or off, or changing a light's type, re-allocates the shadow maps.
#include "tessera/render/renderer.hpp"

namespace tessera::ui {

// Returns true when anything changed this frame.
bool editLights(render::Renderer& renderer);

}  // namespace tessera::ui
