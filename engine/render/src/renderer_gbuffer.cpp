#include "tessera/render/renderer.hpp"

// Deferred shading's part of the scene pass (issue #17, docs/architecture.md "Deferred shading"): the framebuffer
// of a pass's target and G-buffer, the two groups of objects drawn into it, and which post passes it feeds.
namespace tessera::render {

using describe::PassDesc;

const gl::Framebuffer* Renderer::gbufferFramebuffer(const PassDesc& pass, std::size_t index, RenderTarget& target) {
    if (pass.gbuffer.empty() || (!pass.gbufferIf.empty() && !mPipeline.switchOn(pass.gbufferIf)) || target.samples > 1) return nullptr;
    std::vector<RenderTarget*> gbuffer;
    for (const std::string& name : pass.gbuffer) {
        RenderTarget* t = mTargets.find(name);
        if (!t || !t->color || t->samples > 1 || t->width != target.width || t->height != target.height) return nullptr;
        gbuffer.push_back(t);
    }
    GbufferFramebuffer& g = mGbufferFramebuffers[index];
    if (g.generation != mTargets.generation()) {
        g.framebuffer = gl::Framebuffer("pass " + pass.name + " G-buffer");
        g.framebuffer.attach(GL_COLOR_ATTACHMENT0, target.color);
        if (target.depth) g.framebuffer.attach(GL_DEPTH_ATTACHMENT, target.depth);
        for (std::size_t k = 0; k < gbuffer.size(); ++k)
            g.framebuffer.attach(static_cast<GLenum>(GL_COLOR_ATTACHMENT1 + k), gbuffer[k]->color);
        g.generation = mTargets.generation();
    }
    return &g.framebuffer;
}

bool Renderer::readsUndrawnGbuffer(const PassDesc& pass) const {
    for (const PassDesc& scene : mPipeline.passes)
        for (const std::string& name : scene.gbuffer)
            for (const auto& [param, reference] : pass.inputs)
                if (reference.substr(0, reference.find('.')) == name && !mGbufferDrawn.count(name)) return true;
    return false;
}

void Renderer::drawWithGbuffer(const PassDesc& pass, const gl::Framebuffer& gbuffer, std::span<const GLenum> allBuffers, const FrameBlock& frame,
                               PassCounters& counters, DrawOrder order, bool wireframe) {
    // Objects that light themselves first, into the target alone: the G-buffer keeps "nothing here" under them,
    // and a deferred object drawn later in front of one writes all of it.
    std::map<const effect::Material*, bool> deferred;
    const auto isDeferred = [&deferred](const RenderObject& o) {
        auto [it, added] = deferred.try_emplace(o.material, false);
        if (added) it->second = o.material->drawProgram(describe::PassKind::GBuffer) != nullptr;
        return it->second;
    };
    const GLenum first[] = {GL_COLOR_ATTACHMENT0};
    gbuffer.drawBuffers(first);
    mDrawer.drawObjects(describe::PassKind::Forward, [&](const RenderObject& o) { return o.queue == pass.queue && !isDeferred(o); }, &frame.viewProjection,
                        counters, order, wireframe);
    gbuffer.drawBuffers(allBuffers);
    PassCounters deferredCounters{counters.pass + " (G-buffer)"};
    mDrawer.drawObjects(describe::PassKind::GBuffer, [&](const RenderObject& o) { return o.queue == pass.queue && isDeferred(o); }, &frame.viewProjection,
                        deferredCounters, order, wireframe);
    mCounters.push_back(std::move(deferredCounters));
    mGbufferDrawn.insert(pass.gbuffer.begin(), pass.gbuffer.end());
}

}  // namespace tessera::render
