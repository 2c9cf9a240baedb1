#pragma once
// Inspectors generated from descriptor metadata, never written per effect: one widget per parameter the
// effect declares, chosen by its type, range and UI hint (sliders in the declared range, drags for `ui: drag`,
// colour pickers, checkboxes, ints, vec2-4, mat4, arrays element by element; `ui: hidden` skipped), with
// the description as tooltip. Textures are listed with their file and a small preview.
#include <string>
#include <vector>

#include "tessera/effect/material.hpp"

namespace tessera::ui {

// SameLine() when an item showing `next` (a button's or radio's label, a text) still fits on this line of the
// window; otherwise it starts the next line, so rows of buttons wrap in a narrow panel instead of being cut.
// `extra`: room the item needs beside its text (a radio button's circle).
void sameLineIfFits(const char* next, float extra = 0.0f);

// Draws the numeric parameters and applies changes with Material::set. Returns the names changed this frame.
std::vector<std::string> inspectParameters(effect::Material& material);
// Why the shader ignores parameter `p` now ("ignored: useRoughnessMap is on": its ignored_when switch is on);
// empty when it reads it. The inspector dims such a value and shows this under it.
[[nodiscard]] std::string ignoredBecause(const effect::Material& material, const describe::ParameterDesc& p);
// Lists the texture parameters: name, file, and a preview of the texture the material draws with. Returns the
// 2D texture parameter whose row the mouse is over (where a dropped image file goes), empty when none.
std::string inspectTextures(const effect::Material& material, const effect::TextureCache& textures, float previewSize = 56.0f);

}  // namespace tessera::ui
