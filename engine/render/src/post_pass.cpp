// The post and copy pass executors: a post material over its target (a compute dispatch or a full-screen
// triangle), and a blit of one target into another.
#include "frame_passes.hpp"

namespace tessera::render {

using describe::PassDesc;

namespace {

bool usesCompute(const describe::PipelineDesc& pipeline, const PassDesc& pass) {
    return pass.form == PassDesc::Form::Compute || (pass.form == PassDesc::Form::Default && pipeline.computeByDefault);
}

// Disabled: the bypass input handed through unchanged, so later passes still read a complete chain. Where the
// input has the output's size the output reads as the input for the rest of the frame (RenderTargets::alias); a
// target of another size gets a filtered copy.
void bypass(PassContext& c, const PassDesc& pass, RenderTarget& target) {
    for (const auto& [param, reference] : pass.inputs)
        if (param == pass.bypass) {
            const std::string source = reference.substr(0, reference.find('.'));
            RenderTarget* from = c.targets.find(source);
            if (!from || !from->color || target.samples != 1) continue;
            if (from->width == target.width && from->height == target.height) {
                c.targets.alias(pass.target, source);
                continue;
            }
            from->resolve();
            from->framebuffer.blitTo(target.framebuffer.id(), from->width, from->height, target.width, target.height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
        }
}

}  // namespace

void runPostPass(PassContext& c, const PassDesc& pass, effect::Material& material, const gl::VertexArray& emptyVertexArray) {
    RenderTarget* target = c.targets.write(pass.target);
    if (!target) return;
    if (!pass.enabledIf.empty() && !c.pipeline.switchOn(pass.enabledIf)) {
        bypass(c, pass, *target);
        return;
    }
    // A compute pass writes the target's texture as an image, which a multisampled target only gets by resolve:
    // a pass over one (the sky) draws its fragment form into the samples.
    const bool compute = usesCompute(c.pipeline, pass) && material.effect().hasVariant(describe::PassKind::Compute) && target->samples == 1;
    const effect::CompiledProgram* program = material.drawProgram(compute ? describe::PassKind::Compute : describe::PassKind::Forward);
    if (!program) return;
    c.drawer.setFrameBlock(cameraFrame(c.camera, target->width, target->height, c.settings.time, &c.temporal));
    c.state.useProgram(program->program.id());
    material.bind(c.state);
    for (const auto& [param, reference] : pass.inputs) {
        const gl::Texture* texture = c.targets.texture(reference);
        for (const effect::ParameterSlot& slot : material.effect().slots())
            if (slot.name == param && slot.textureUnit >= 0 && texture) {
                c.state.bindTexture(slot.textureUnit, texture->id());
                c.state.bindSampler(slot.textureUnit, c.engineTextures.linearClamp->id());
            }
    }
    bindEngineTextures(*program, c.engineTextures, c.state);
    if (compute) {
        // The output image is image unit 0; work groups of 8x8 (shaders/include/tessera/post_compute.glsl).
        program->setImageUnit("tessera_output", 0);
        c.state.bindImage(0, target->color.id(), GL_READ_WRITE, target->color.internalFormat());
        c.state.dispatch(static_cast<GLuint>((target->width + 7) / 8), static_cast<GLuint>((target->height + 7) / 8), 1);
        // Later passes sample what this one wrote, or blit it.
        c.state.memoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
        return;
    }
    c.state.bindFramebuffer(target->drawInto().id());
    c.state.viewport(0, 0, target->width, target->height);
    c.state.apply(program->raster);
    c.state.bindVertexArray(emptyVertexArray.id());
    c.state.drawArrays(GL_TRIANGLES, 3);
}

CopyResult runCopyPass(PassContext& c, const PassDesc& pass) {
    RenderTarget* from = c.targets.find(pass.from);
    RenderTarget* to = c.targets.write(pass.target);
    if (!from || !to || from->width != to->width || from->height != to->height) return {};
    if (pass.swap) {
        // Checked at load: one format, size and sample count, no depth. Nothing caches a target's texture past a pass.
        std::swap(from->color, to->color);
        std::swap(from->framebuffer, to->framebuffer);
        return {};
    }
    from->resolve();
    GLbitfield mask = 0;
    if (from->color && to->color) mask |= GL_COLOR_BUFFER_BIT;
    if (from->depth && to->depth) mask |= GL_DEPTH_BUFFER_BIT;
    if (!mask) return {};
    from->framebuffer.blitTo(to->framebuffer.id(), from->width, from->height, to->width, to->height, mask, GL_NEAREST);
    CopyResult out;
    if (to->depth && (mask & GL_DEPTH_BUFFER_BIT)) out.depth = &to->depth;
    if (to->color && (mask & GL_COLOR_BUFFER_BIT)) {
        if (to->color.levels() > 1) to->color.generateMipmaps();  // the blurred levels transmission reads by roughness
        out.color = &to->color;
    }
    return out;
}

}  // namespace tessera::render
