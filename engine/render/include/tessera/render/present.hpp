#pragma once
// Getting a frame onto a window: the renderer draws into its pipeline's output target (an FBO); this copies
// it to the default framebuffer, which the UI then draws over. Kept out of Renderer so headless code never
// touches framebuffer 0.
#include "tessera/asset/image_data.hpp"
#include "tessera/render/renderer.hpp"

namespace tessera::render {

// Blits the output target to the default framebuffer (scaled if the sizes differ) and leaves the default
// framebuffer bound with a full-window viewport, through the renderer's state tracker.
void presentToDefaultFramebuffer(Renderer& renderer, int width, int height);
// Clears the default framebuffer (no scene loaded yet) and leaves it bound, like presentToDefaultFramebuffer.
void clearDefaultFramebuffer(gl::StateTracker& state, int width, int height);
// The default framebuffer's back buffer as 8-bit RGBA, top row first (screenshots of the window, UI included).
[[nodiscard]] asset::ImageData readDefaultFramebuffer(gl::StateTracker& state, int width, int height);

}  // namespace tessera::render
