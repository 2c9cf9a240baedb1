// The scene pass executor: a pipeline pass's queue into its target, with the depth pre-pass, and deferred shading's
// part (docs/architecture.md "Deferred shading"): the framebuffer of a pass's target and G-buffer, the two groups of
// objects drawn into it, and which post passes it feeds.
#include <algorithm>
#include <map>
#include <span>

#include "frame_passes.hpp"
#include "tessera/render/gpu_mesh.hpp"
#include "tessera/render/render_object.hpp"

namespace tessera::render {

using describe::PassDesc;

namespace {

// The framebuffer of the pass's target and G-buffer, or nullptr when the pass has none or cannot use it this frame
// (its switch off, a multisampled target).
const gl::Framebuffer* gbufferFramebuffer(PassContext& c, const PassDesc& pass, RenderTarget& target, GbufferFramebuffer& g) {
    if (pass.gbuffer.empty() || (!pass.gbufferIf.empty() && !c.pipeline.switchOn(pass.gbufferIf)) || target.samples > 1) return nullptr;
    std::vector<RenderTarget*> gbuffer;
    for (const std::string& name : pass.gbuffer) {
        RenderTarget* t = c.targets.find(name);
        if (!t || !t->color || t->samples > 1 || t->width != target.width || t->height != target.height) return nullptr;
        gbuffer.push_back(t);
    }
    if (g.generation != c.targets.generation()) {
        g.framebuffer = gl::Framebuffer("pass " + pass.name + " G-buffer");
        g.framebuffer.attach(GL_COLOR_ATTACHMENT0, target.color);
        if (target.depth) g.framebuffer.attach(GL_DEPTH_ATTACHMENT, target.depth);
        for (std::size_t k = 0; k < gbuffer.size(); ++k)
            g.framebuffer.attach(static_cast<GLenum>(GL_COLOR_ATTACHMENT1 + k), gbuffer[k]->color);
        g.generation = c.targets.generation();
    }
    return &g.framebuffer;
}

// The pass's queue into `gbuffer`: objects that light themselves into attachment 0 alone, then those with a
// `gbuffer` variant into every attachment.
void drawWithGbuffer(PassContext& c, const PassDesc& pass, const gl::Framebuffer& gbuffer, std::span<const GLenum> allBuffers, const FrameBlock& frame,
                     PassCounters& counters, DrawOrder order) {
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
    c.drawer.drawObjects(describe::PassKind::Forward, [&](const RenderObject& o) { return o.queue == pass.queue && !isDeferred(o); },
                         &frame.viewProjection, counters, order, c.settings.wireframe);
    gbuffer.drawBuffers(allBuffers);
    PassCounters deferredCounters{counters.pass + " (G-buffer)"};
    c.drawer.drawObjects(describe::PassKind::GBuffer, [&](const RenderObject& o) { return o.queue == pass.queue && isDeferred(o); }, &frame.viewProjection,
                         deferredCounters, order, c.settings.wireframe);
    c.counters.push_back(std::move(deferredCounters));
}

// Clears obey the write masks: they are opened first. Zero in a G-buffer attachment is "nothing for the lighting
// pass here" (tessera/gbuffer.glsl).
void clearPassTarget(PassContext& c, const PassDesc& pass, const RenderTarget& target, const gl::Framebuffer& framebuffer, std::size_t attachments) {
    gl::RasterState open;
    open.colorWrite = true;
    open.depthWrite = true;
    c.state.apply(open);
    if (pass.clearColor) framebuffer.clearColor(&pass.clearColor->x);
    if (pass.clearDepth && target.depth) framebuffer.clearDepth(1.0f);
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    for (std::size_t k = 1; k < attachments; ++k) framebuffer.clearColor(zero, static_cast<int>(k));
}

}  // namespace

bool readsUndrawnGbuffer(const describe::PipelineDesc& pipeline, const PassDesc& pass, const std::set<std::string>& gbufferDrawn) {
    for (const PassDesc& scene : pipeline.passes)
        for (const std::string& name : scene.gbuffer)
            for (const auto& [param, reference] : pass.inputs)
                if (reference.substr(0, reference.find('.')) == name && !gbufferDrawn.count(name)) return true;
    return false;
}

void runScenePass(PassContext& c, const PassDesc& pass, GbufferFramebuffer& gbufferCache, std::set<std::string>& gbufferDrawn) {
    RenderTarget* target = c.targets.write(pass.target);
    if (!target) return;
    // A motion pass with nothing that moved into a target it cleared and left so: nothing to draw or clear (its
    // clear of a full-resolution target and depth cost 0.44 ms of an H200's frame).
    const auto moved = [&pass](const RenderObject& o) { return o.queue == pass.queue && o.moved && o.shown(); };
    const bool anyMoved = pass.motion && std::any_of(c.objects.begin(), c.objects.end(), moved);
    if (pass.motion && !anyMoved && target->clean) {
        c.counters.push_back(PassCounters{pass.name});
        return;
    }
    const gl::Framebuffer* gbuffer = gbufferFramebuffer(c, pass, *target, gbufferCache);
    const gl::Framebuffer& framebuffer = gbuffer ? *gbuffer : target->drawInto();
    // Attachment 0 is the target; 1... the G-buffer, which only objects with a `gbuffer` variant write.
    std::vector<GLenum> allBuffers{GL_COLOR_ATTACHMENT0};
    for (std::size_t k = 0; gbuffer && k < pass.gbuffer.size(); ++k) allBuffers.push_back(static_cast<GLenum>(GL_COLOR_ATTACHMENT1 + k));
    if (gbuffer) gbuffer->drawBuffers(allBuffers);
    c.state.bindFramebuffer(framebuffer.id());
    c.state.viewport(0, 0, target->width, target->height);
    if (pass.clearColor || pass.clearDepth || gbuffer) clearPassTarget(c, pass, *target, framebuffer, gbuffer ? allBuffers.size() : 1);
    const FrameBlock frame = cameraFrame(c.camera, target->width, target->height, c.settings.time, &c.temporal);
    c.drawer.setFrameBlock(frame);
    PassCounters counters{pass.name.empty() ? std::string(enumName(pass.queue)) : pass.name};
    const describe::Queue queue = pass.queue;
    const DrawOrder order = queue == describe::Queue::Transparent ? DrawOrder::BackToFront : DrawOrder::State;
    c.drawer.setCamera(frame);
    const auto inQueue = [queue](const RenderObject& o) { return o.queue == queue; };
    if (pass.motion) {
        // The objects that moved, with their motion variants, built when an object first needs one.
        for (const RenderObject& o : c.objects)
            if (moved(o) && !o.material->drawProgram(describe::PassKind::Motion)) {
                Diagnostics d;
                (void)o.material->program(describe::PassKind::Motion, d);
                if (d.hasErrors() && c.reported.insert(o.material).second) c.logger.warning(d.str());
            }
        c.drawer.setPassDepth(0, 0.0f);
        c.drawer.drawObjects(describe::PassKind::Motion, moved, &frame.viewProjection, counters, order);
        c.counters.push_back(std::move(counters));
        target->clean = !anyMoved;
        return;
    }
    // The pipeline's depth_prepass: the opaque queue's depth first, then its colour where the depth is equal.
    const bool prepass = c.pipeline.depthPrepass && queue == describe::Queue::Opaque && !pass.depthOnly && target->depth;
    if (prepass) {
        PassCounters early{counters.pass + " (depth pre-pass)"};
        c.drawer.setPassDepth(0, 1.0f);
        // Tessellated objects stay out: their depth-only variants did not reproduce the colour pass's depth
        // everywhere (a few pixels at the temple's horizon; tests/gl/light_clusters_test.cpp), so they are
        // only tested against the others' depth.
        const auto flat = [queue](const RenderObject& o) { return o.queue == queue && !o.mesh->patches; };
        c.drawer.drawObjects(describe::PassKind::Shadow, flat, &frame.viewProjection, early, order);
        c.counters.push_back(std::move(early));
    }
    GLenum depthFunc = prepass ? GL_LEQUAL : 0;
    if (pass.depthTest) depthFunc = effect::rasterState(describe::RenderState{.depthTest = *pass.depthTest}).depthFunc;
    c.drawer.setPassDepth(depthFunc, pass.depthOnly ? 1.0f : 0.0f);
    if (gbuffer && !pass.depthOnly) {
        drawWithGbuffer(c, pass, *gbuffer, allBuffers, frame, counters, order);
        gbufferDrawn.insert(pass.gbuffer.begin(), pass.gbuffer.end());
    } else {
        // A depth-only pass draws each object's depth-only (shadow) variant from the camera.
        c.drawer.drawObjects(pass.depthOnly ? describe::PassKind::Shadow : describe::PassKind::Forward, inQueue, &frame.viewProjection, counters, order,
                             c.settings.wireframe && !pass.depthOnly);
    }
    c.drawer.setPassDepth(0, 0.0f);
    c.counters.push_back(std::move(counters));
}

}  // namespace tessera::render
