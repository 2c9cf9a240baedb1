#pragma once
// The pass executors a FrameRenderer calls, one per pass type of a pipeline file: each gets what it draws with as
// data (PassContext) and reaches nothing else of the frame. Private to engine/render.
#include <set>
#include <string>
#include <vector>

#include "tessera/core/log.hpp"
#include "tessera/describe/pipeline_desc.hpp"
#include "tessera/describe/scene_desc.hpp"
#include "tessera/render/blocks.hpp"
#include "tessera/render/engine_textures.hpp"
#include "tessera/render/frame_settings.hpp"
#include "tessera/render/render_object.hpp"
#include "tessera/render/render_targets.hpp"
#include "tessera/render/scene_drawer.hpp"

namespace tessera::render {

// What every pass of one frame draws with.
struct PassContext {
    gl::StateTracker& state;
    SceneDrawer& drawer;  // holds the scene's objects and render world
    RenderTargets& targets;
    const describe::PipelineDesc& pipeline;
    const describe::Camera& camera;
    const FrameSettings& settings;
    const EngineTextures& engineTextures;
    std::vector<PassCounters>& counters;  // the frame's, each pass appends its own
    const TemporalState& temporal;         // the main camera's jitter and last frame
    const std::vector<RenderObject>& objects;  // the scene's (the motion pass builds their motion variants)
    const Logger& logger;
    std::set<const effect::Material*>& reported;  // materials whose on-demand variant failed, said once
};

// The camera's frame block for a view of `width` x `height` at `time`; with `temporal`, jittered by it and
// carrying its last frame.
[[nodiscard]] FrameBlock cameraFrame(const describe::Camera& camera, int width, int height, float time, const TemporalState* temporal = nullptr);
// The Halton (2,3) offset of frame `index` in pixels, each coordinate in [-0.5, 0.5).
[[nodiscard]] glm::vec2 jitterOffset(int index);

// A scene pass (scene_pass.cpp): the pass's queue into its target, with a depth pre-pass when the pipeline asks, into
// the target and its G-buffer when it has one (`gbuffer`: that framebuffer, made again when the targets changed;
// `gbufferDrawn` gets the G-buffer targets it wrote).
void runScenePass(PassContext& c, const describe::PassDesc& pass, GbufferFramebuffer& gbuffer, std::set<std::string>& gbufferDrawn);
// The pass reads a G-buffer target no scene pass wrote this frame (its switch off, a multisampled target).
[[nodiscard]] bool readsUndrawnGbuffer(const describe::PipelineDesc& pipeline, const describe::PassDesc& pass, const std::set<std::string>& gbufferDrawn);

// A post pass (post_pass.cpp): `material` over its target, as a compute dispatch or a full-screen triangle drawn with
// `emptyVertexArray`; a disabled one hands its bypass input through.
void runPostPass(PassContext& c, const describe::PassDesc& pass, effect::Material& material, const gl::VertexArray& emptyVertexArray);
// A copy pass: colour and depth blitted; returns the depth it wrote (the scene depth later passes read), or nullptr.
// A copy pass (post_pass.cpp): `from` into `target`; a colour target with mips gets them made. What it copied.
struct CopyResult {
    const gl::Texture* depth = nullptr;
    const gl::Texture* color = nullptr;
};
CopyResult runCopyPass(PassContext& c, const describe::PassDesc& pass);

}  // namespace tessera::render
