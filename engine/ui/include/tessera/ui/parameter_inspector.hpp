#pragma once
// Inspectors generated from descriptor metadata, never written per effect: one widget per parameter the
// effect declares, chosen by its type, range and UI hint (sliders in the declared range, drags for `ui: drag`,
// colour pickers, checkboxes, ints, vec2-4, mat4, arrays element by element; `ui: hidden` skipped), with
// the description as tooltip. Textures are listed with their file and a small preview.
#include <string>
#include <vector>

#include "tessera/effect/material.hpp"

namespace tessera::ui {

// Draws the numeric parameters and applies changes with Material::set. Returns the names changed this frame.
std::vector<std::string> inspectParameters(effect::Material& material);
// Lists the texture parameters: name, file, and a preview of the texture the material draws with.
void inspectTextures(const effect::Material& material, const effect::TextureCache& textures, float previewSize = 56.0f);

}  // namespace tessera::ui
