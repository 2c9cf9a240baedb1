#pragma once
// Hot reload status: what is still broken (file:line:col, message, the offending source line), and the last
// rebuilds with their times.
#include "tessera/render/hot_reload.hpp"

namespace tessera::ui {

void drawReloadStatus(const render::HotReloader& reloader);

}  // namespace tessera::ui
