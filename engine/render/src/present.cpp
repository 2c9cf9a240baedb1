#include "tessera/render/present.hpp"

#include <algorithm>

namespace tessera::render {

using namespace describe;  // the descriptions this module builds from

void presentToDefaultFramebuffer(Renderer& renderer, int width, int height) {
    gl::StateTracker& state = renderer.frame().state();
    RenderTarget* output = renderer.frame().findTarget(renderer.frame().pipeline().output);
    state.bindFramebuffer(0);
    state.viewport(0, 0, width, height);
    if (!output || !output->color) {
        clearDefaultFramebuffer(state, width, height);
        return;
    }
    output->resolve();
    const GLenum filter = output->width == width && output->height == height ? GL_NEAREST : GL_LINEAR;
    output->framebuffer.blitTo(0, output->width, output->height, width, height, GL_COLOR_BUFFER_BIT, filter);
}

void clearDefaultFramebuffer(gl::StateTracker& state, int width, int height) {
    state.bindFramebuffer(0);
    state.viewport(0, 0, width, height);
    gl::RasterState open;  // clears obey the colour write mask
    open.colorWrite = true;
    state.apply(open);
    const float grey[4] = {0.12f, 0.12f, 0.14f, 1.0f};
    gl::clearDefaultFramebuffer(grey);
}

asset::ImageData readDefaultFramebuffer(gl::StateTracker& state, int width, int height) {
    asset::ImageData image;
    image.width = width;
    image.height = height;
    image.channels = 4;
    image.type = asset::PixelType::U8;
    std::vector<std::uint8_t> pixels(image.byteSize());
    state.bindFramebuffer(0);
    gl::readDefaultFramebuffer(width, height, pixels.data());
    image.bytes.resize(pixels.size());
    asset::flipRows(pixels.data(), image.bytes.data(), static_cast<std::size_t>(width) * 4, height);
    // The window's alpha is whatever the UI blended into it; a screenshot is opaque.
    for (std::size_t i = 3; i < image.bytes.size(); i += 4) image.bytes[i] = 255;
    return image;
}

}  // namespace tessera::render
