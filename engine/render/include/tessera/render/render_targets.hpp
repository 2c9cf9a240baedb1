#pragma once
// The pipeline's render targets at the current viewport size. Rebuilt when the size changes.
#include <cstdint>
#include <map>
#include <string>

#include "tessera/gl/objects.hpp"
#include "tessera/describe/pipeline_desc.hpp"

namespace tessera::render {

struct RenderTarget {
    describe::TargetDesc desc;
    int width = 0;
    int height = 0;
    gl::Texture color;            // what passes read (the resolved image of a multisampled target)
    gl::Texture depth;
    gl::Framebuffer framebuffer;  // color + depth
    // Multisampled targets (desc.samples > 1): the images draws go into, resolved into color/depth on read.
    int samples = 1;
    gl::Texture multisampleColor;
    gl::Texture multisampleDepth;
    gl::Framebuffer multisampleFramebuffer;
    bool unresolved = false;
    bool clean = false;  // cleared and not drawn into since (a motion pass with nothing to draw then skips its clear)

    // The framebuffer a pass draws into; marks a multisampled target as needing a resolve.
    [[nodiscard]] const gl::Framebuffer& drawInto() {
        unresolved = samples > 1;
        clean = false;
        return samples > 1 ? multisampleFramebuffer : framebuffer;
    }
    // Brings color/depth up to date with the multisampled images (a blit: colour averaged, depth of one sample).
    void resolve();
};

class RenderTargets {
public:
    // `maxSamples`: the device's GL_MAX_SAMPLES (a target asking for more gets that many).
    void resize(const describe::PipelineDesc& pipeline, int width, int height, int maxSamples = 8);
    // The target a pass reads by that name: itself, or what a disabled pass handed through to it this frame.
    [[nodiscard]] RenderTarget* find(const std::string& name);
    // The target a pass writes: always itself (a hand-through to it ends).
    [[nodiscard]] RenderTarget* write(const std::string& name);
    // A disabled pass with a bypass: `name` reads as `source` for the rest of the frame instead of being a copy of it.
    void alias(const std::string& name, const std::string& source);
    void clearAliases() { mAliases.clear(); }
    // "hdr" -> colour texture, "hdr.depth" -> depth texture, resolved first; nullptr when unknown.
    [[nodiscard]] const gl::Texture* texture(const std::string& reference);
    [[nodiscard]] int width() const { return mWidth; }
    [[nodiscard]] int height() const { return mHeight; }
    // Counts the times the targets were made again: what caches a target's textures (a framebuffer of several
    // targets) compares, never the GL names, which a driver may give again to the new textures.
    [[nodiscard]] std::uint64_t generation() const { return mGeneration; }

private:
    std::map<std::string, RenderTarget> mTargets;
    std::map<std::string, std::string> mAliases;  // name -> the target it reads as this frame (never itself an alias)
    int mWidth = 0;
    int mHeight = 0;
    std::uint64_t mGeneration = 0;
};

// The framebuffer of a scene pass's target and G-buffer (attachments 0, 1, ...), kept between frames.
struct GbufferFramebuffer {
    gl::Framebuffer framebuffer;
    std::uint64_t generation = 0;  // of the targets it was made of (RenderTargets::generation; 0: never made)
};

}  // namespace tessera::render
