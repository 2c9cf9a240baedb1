#pragma once
// A scene file loaded for drawing: its RenderScene (what is drawn, with the edit API) and the FrameRenderer that
// draws it with the scene's pipeline. This is what the game, the tools and the tests create; the few calls that need
// both halves are here, everything else is asked of scene() or frame().
#include <memory>
#include <string>

#include "tessera/render/frame_renderer.hpp"
#include "tessera/render/render_scene.hpp"

namespace tessera::render {

class Renderer {
public:
    // Loads the scene file, its pipeline, every material and mesh. All problems of all files come back at once.
    // `pipelineOverride` replaces the scene's pipeline file (benchmarks compare pipelines on one scene).
    // `state` is the tracker of the context it draws in (one per context, owned by whoever made the context).
    // `scenePath` may name a model file (.gltf, .glb, ...), which is then viewed with its camera `camera` (-1:
    // its first, or one framing it), the default sky and sun, and the forward pipeline.
    static Result<std::unique_ptr<Renderer>> create(effect::Library& library, gl::StateTracker& state, const std::string& scenePath, const Logger& logger,
                                                    const std::string& pipelineOverride = {}, int camera = -1);

    [[nodiscard]] RenderScene& scene() { return *mScene; }
    [[nodiscard]] const RenderScene& scene() const { return *mScene; }
    [[nodiscard]] FrameRenderer& frame() { return *mFrame; }
    [[nodiscard]] const FrameRenderer& frame() const { return *mFrame; }

    void render(const FrameSettings& settings) { mFrame->render(*mScene, settings); }
    [[nodiscard]] asset::ImageData readOutput() { return mFrame->readOutput(); }
    [[nodiscard]] Diagnostics setQuality(const std::string& name) { return mFrame->setQuality(*mScene, name); }
    void requestPick(int x, int y) { mFrame->requestPick(*mScene, x, y); }
    [[nodiscard]] std::optional<int> pickResult(bool wait = false) { return mFrame->pickResult(wait); }
    [[nodiscard]] LightReport lightReport(bool wait) { return mFrame->lightReport(*mScene, wait); }
    [[nodiscard]] const std::vector<PassCounters>& resolvedCounters() { return mFrame->resolvedCounters(*mScene); }

private:
    Renderer() = default;
    // The frame goes first: nothing of it points into the scene, but its draws were made of the scene's objects.
    std::unique_ptr<RenderScene> mScene;
    std::unique_ptr<FrameRenderer> mFrame;
};

}  // namespace tessera::render
