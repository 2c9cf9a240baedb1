#include "tessera/render/renderer.hpp"

#include <algorithm>

namespace tessera::render {

Result<std::unique_ptr<Renderer>> Renderer::create(effect::Library& library, gl::StateTracker& state, const std::string& scenePath, const Logger& logger,
                                                   const std::string& pipelineOverride, int camera) {
    auto sceneDesc = describe::loadScene(scenePath, library.roots(), camera);
    if (!sceneDesc) return sceneDesc.diagnostics();
    Diagnostics d = sceneDesc.diagnostics();  // warnings (e.g. an old shadow bias key)
    describe::SceneDesc desc = sceneDesc.take();
    if (!pipelineOverride.empty()) desc.pipeline = pipelineOverride;
    auto pipeline = describe::loadPipeline(desc.pipeline, library.roots());
    if (!pipeline) return pipeline.diagnostics();
    const int shadowBudget = pipeline->lighting.shadowBudget;
    std::unique_ptr<Renderer> renderer(new Renderer());
    // Both halves are built before either's problems are reported, so a load shows all of them.
    auto scene = RenderScene::create(library, state, std::move(desc), scenePath, shadowBudget, logger);
    auto frame = FrameRenderer::create(library, state, pipeline.take(), logger);
    d.append(scene.diagnostics());
    d.append(frame.diagnostics());
    if (!scene || !frame) return d;
    renderer->mScene = scene.take();
    renderer->mFrame = frame.take();
    // Transmissive materials refract the opaque scene a colour copy pass makes; without one they see black.
    if (renderer->mScene->readsEngineTexture("tessera_sceneColor")) {
        const describe::PipelineDesc& p = renderer->mFrame->pipeline();
        const bool copiesColour = std::any_of(p.passes.begin(), p.passes.end(), [&](const describe::PassDesc& pass) {
            const describe::TargetDesc* t = p.target(pass.target);
            return pass.type == describe::PassType::Copy && t && t->format != describe::TargetFormat::Depth;
        });
        if (!copiesColour)
            d.warning(SourcePos{p.path}, "the scene has transmissive materials (KHR_materials_transmission), but the pipeline has no copy pass into a "
                                         "colour target with mips before its transparent queue (data/pipelines/forward.pipeline.yaml's 'copy colour'): "
                                         "they show black behind them");
    }
    // A model viewer shows the whole model sharp.
    if (renderer->mScene->modelView() && !renderer->mScene->models().empty()) renderer->mFrame->setSwitch("dof", false);
    return Result<std::unique_ptr<Renderer>>(std::move(renderer), std::move(d));
}

}  // namespace tessera::render
