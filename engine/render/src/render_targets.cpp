#include "tessera/render/render_targets.hpp"

#include <algorithm>
#include <cmath>

namespace tessera::render {

using namespace describe;  // the descriptions this module builds from

namespace {
GLenum internalFormat(TargetFormat format) {
    switch (format) {
        case TargetFormat::Rgba8: return GL_RGBA8;
        case TargetFormat::Rgba16f: return GL_RGBA16F;
        case TargetFormat::Rgba32f: return GL_RGBA32F;
        case TargetFormat::R32f: return GL_R32F;
        case TargetFormat::Depth: return GL_DEPTH_COMPONENT32F;
    }
    return GL_RGBA8;
}
}  // namespace

void RenderTarget::resolve() {
    if (!unresolved) return;
    unresolved = false;
    GLbitfield mask = 0;
    if (multisampleColor) mask |= GL_COLOR_BUFFER_BIT;
    if (multisampleDepth) mask |= GL_DEPTH_BUFFER_BIT;
    multisampleFramebuffer.blitTo(framebuffer.id(), width, height, width, height, mask, GL_NEAREST);
}

void RenderTargets::resize(const PipelineDesc& pipeline, int width, int height, int maxSamples) {
    // A quality preset may change a target's samples between frames: the targets are made again then.
    const bool sameSamples = mTargets.size() == pipeline.targets.size() &&
                             std::all_of(pipeline.targets.begin(), pipeline.targets.end(), [&](const TargetDesc& desc) {
                                 const auto it = mTargets.find(desc.name);
                                 return it != mTargets.end() && it->second.desc.samples == desc.samples;
                             });
    if (width == mWidth && height == mHeight && sameSamples) return;
    mTargets.clear();
    ++mGeneration;
    mWidth = width;
    mHeight = height;
    for (const TargetDesc& desc : pipeline.targets) {
        RenderTarget t;
        t.desc = desc;
        t.width = std::max(1, static_cast<int>(std::lround(static_cast<float>(width) * desc.scale)));
        t.height = std::max(1, static_cast<int>(std::lround(static_cast<float>(height) * desc.scale)));
        const int maxMips = 1 + static_cast<int>(std::floor(std::log2(static_cast<double>(std::max(t.width, t.height)))));
        const int mips = std::min(desc.mips, maxMips);
        t.framebuffer = gl::Framebuffer("target " + desc.name);
        if (desc.format == TargetFormat::Depth) {
            t.depth = gl::Texture("target " + desc.name + " depth", GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, t.width, t.height, 1);
            t.framebuffer.attach(GL_DEPTH_ATTACHMENT, t.depth);
            t.framebuffer.drawBuffers({});
        } else {
            t.color = gl::Texture("target " + desc.name, GL_TEXTURE_2D, internalFormat(desc.format), t.width, t.height, mips);
            t.color.parameter(GL_TEXTURE_MIN_FILTER, mips > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
            t.color.parameter(GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            t.color.parameter(GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            t.color.parameter(GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
            t.framebuffer.attach(GL_COLOR_ATTACHMENT0, t.color);
            const GLenum buffers[] = {GL_COLOR_ATTACHMENT0};
            t.framebuffer.drawBuffers(buffers);
            if (desc.depth) {
                t.depth = gl::Texture("target " + desc.name + " depth", GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, t.width, t.height, 1);
                t.framebuffer.attach(GL_DEPTH_ATTACHMENT, t.depth);
            }
        }
        t.samples = std::clamp(desc.samples, 1, std::max(1, maxSamples));
        if (t.samples > 1 && t.color) {
            t.multisampleFramebuffer = gl::Framebuffer("target " + desc.name + " multisampled");
            t.multisampleColor = gl::Texture("target " + desc.name + " multisampled", GL_TEXTURE_2D_MULTISAMPLE, internalFormat(desc.format), t.width,
                                             t.height, 1, t.samples);
            t.multisampleFramebuffer.attach(GL_COLOR_ATTACHMENT0, t.multisampleColor);
            const GLenum buffers[] = {GL_COLOR_ATTACHMENT0};
            t.multisampleFramebuffer.drawBuffers(buffers);
            if (desc.depth) {
                t.multisampleDepth = gl::Texture("target " + desc.name + " multisampled depth", GL_TEXTURE_2D_MULTISAMPLE, GL_DEPTH_COMPONENT32F,
                                                 t.width, t.height, 1, t.samples);
                t.multisampleFramebuffer.attach(GL_DEPTH_ATTACHMENT, t.multisampleDepth);
            }
        } else {
            t.samples = 1;
        }
        if (t.depth) {
            t.depth.parameter(GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            t.depth.parameter(GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            t.depth.parameter(GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            t.depth.parameter(GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        }
        mTargets.emplace(desc.name, std::move(t));
    }
}

RenderTarget* RenderTargets::find(const std::string& name) {
    const auto alias = mAliases.find(name);
    auto it = mTargets.find(alias == mAliases.end() ? name : alias->second);
    return it == mTargets.end() ? nullptr : &it->second;
}

RenderTarget* RenderTargets::write(const std::string& name) {
    mAliases.erase(name);
    auto it = mTargets.find(name);
    return it == mTargets.end() ? nullptr : &it->second;
}

void RenderTargets::alias(const std::string& name, const std::string& source) {
    const auto through = mAliases.find(source);
    const std::string real = through == mAliases.end() ? source : through->second;
    if (real == name) mAliases.erase(name);
    else mAliases[name] = real;
}

const gl::Texture* RenderTargets::texture(const std::string& reference) {
    const auto dot = reference.find('.');
    RenderTarget* t = find(reference.substr(0, dot));
    if (!t) return nullptr;
    t->resolve();
    if (dot != std::string::npos) return reference.substr(dot + 1) == "depth" && t->depth ? &t->depth : nullptr;
    return t->color ? &t->color : (t->depth ? &t->depth : nullptr);
}

}  // namespace tessera::render
