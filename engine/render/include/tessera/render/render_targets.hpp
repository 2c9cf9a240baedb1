#pragma once
// The pipeline's render targets at the current viewport size. Rebuilt when the size changes.
#include <map>
#include <string>

#include "tessera/gl/objects.hpp"
#include "tessera/describe/pipeline_desc.hpp"

namespace tessera::render {

struct RenderTarget {
    describe::TargetDesc desc;
    int width = 0;
    int height = 0;
    gl::Texture color;
    gl::Texture depth;
    gl::Framebuffer framebuffer;
};

class RenderTargets {
public:
    void resize(const describe::PipelineDesc& pipeline, int width, int height);
    [[nodiscard]] RenderTarget* find(const std::string& name);
    // "hdr" -> colour texture, "hdr.depth" -> depth texture; nullptr when unknown.
    [[nodiscard]] const gl::Texture* texture(const std::string& reference);
    [[nodiscard]] int width() const { return mWidth; }
    [[nodiscard]] int height() const { return mHeight; }

private:
    std::map<std::string, RenderTarget> mTargets;
    int mWidth = 0;
    int mHeight = 0;
};

}  // namespace tessera::render
