#pragma once
// The pipeline file: render targets and the ordered list of passes.
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/asset/asset_roots.hpp"
#include "tessera/describe/document.hpp"
#include "tessera/describe/material_desc.hpp"
#include "tessera/describe/render_state.hpp"
#include "tessera/describe/scene_desc.hpp"

namespace tessera::describe {

inline constexpr int kPipelineSchemaVersion = 1;

enum class TargetFormat { Rgba8, Rgba16f, Rgba32f, R32f, Depth };

struct TargetDesc {
    std::string name;
    SourcePos pos;
    TargetFormat format = TargetFormat::Rgba16f;
    float scale = 1.0f;  // size relative to the viewport
    bool depth = false;  // a depth attachment besides the colour one
    int mips = 1;
    // Multisampled (2, 4, 8): scene passes draw into a multisampled image, resolved into this target's texture
    // the first time something reads it after a draw (a post pass, a copy, the output).
    int samples = 1;
};

enum class PassType { Shadows, Scene, Post, Copy, Ui };

struct PassDesc {
    PassType type = PassType::Scene;
    SourcePos pos;
    std::string name;
    // scene
    Queue queue = Queue::Opaque;
    std::string target;  // scene and post output
    std::optional<glm::vec4> clearColor;
    bool clearDepth = false;
    // A depth pre-pass: the queue's objects drawn depth only (their shadow variants, from the camera), pushed
    // back by one depth unit so the colour pass after it (`depth_test: lequal`) shades each pixel once.
    bool depthOnly = false;
    // A scene pass of the objects that moved since the last frame, each drawn with its motion variant (screen motion
    // into the target's colour, temporal anti-aliasing).
    bool motion = false;
    std::optional<DepthTest> depthTest;  // overrides the materials' depth test in this pass
    // Deferred shading (issue #17): colour targets drawn together with `target` (attachments 1, 2, ...) into which
    // objects whose effect has a `gbuffer` variant write their surface (the effect's lighting left to a later
    // pass that reads them); every other object draws its forward variant into `target` alone. Used while the
    // switch `gbuffer_if` is on (always without one) and every target has one sample; otherwise the pass draws
    // everything forward, and post passes that read these targets are skipped that frame.
    std::vector<std::string> gbuffer;
    std::string gbufferIf;
    // copy: `from` target into `target` (colour into colour, depth into depth). The last copied depth is what
    // effects read as `tessera_sceneDepth` (water thickness, soft particles).
    std::string from;
    // `swap: true`: the two colour targets (one format, one size, one sample) trade their images instead of one being
    // copied into the other: a history kept for the next frame at no cost.
    bool swap = false;
    // post
    std::string effect;
    std::vector<std::pair<std::string, std::string>> inputs;  // sampler parameter -> target name ("name.depth" for depth)
    std::vector<MaterialValue> parameters;
    std::vector<AxisChoice> axes;  // the effect's permutation axes this pass picks (`axes:`), checked when it is built
    std::string enabledIf;  // a pipeline switch (see PipelineDesc::switches); empty: always on
    std::string bypass;     // when disabled: copy this input's target to the output instead (keeps the chain whole)
    enum class Form { Default, Fragment, Compute } form = Form::Default;  // `auto` (the pipeline's post_form), fragment, compute
};

// How lit effects find their lights (engine/render light_clusters.hpp, README "Many lights"):
// - clustered: the view split into grid.x * grid.y tiles * grid.z depth slices (exponential from the camera's
//   near to far plane); a compute pass lists each cluster's point and spot lights (at most `capacity`, more is
//   reported), every lit pixel loops over its cluster's list and the directional lights;
// - reference: the seed's loop, every pixel over every light of the scene;
// - auto: the renderer picks (method_choice.hpp).
// At most `shadow_budget` point and spot lights get a shadow map each frame: those that matter most (directional
// lights always have theirs).
struct LightingDesc {
    enum class Method { Auto, Reference, Clustered } method = Method::Auto;
    glm::ivec3 grid{32, 18, 48};  // docs/benchmarks.md "Many lights": 0.56x the frame of 16x9x24 at 1024 lights on llvmpipe, equal at 8
    int capacity = 128;
    int shadowBudget = 16;
    SourcePos pos;
};
inline constexpr int kMaxClusterCapacity = 1024;
inline constexpr int kMaxShadowBudget = 64;

// A quality preset (`quality: {low: {...}}`): what it changes over the file's own settings, which are the
// preset "high". Switches, and parameter values for every material of an effect (the terrain's tessellation).
struct QualityPreset {
    std::string name;
    SourcePos pos;
    std::vector<std::pair<std::string, bool>> switches;
    std::vector<std::pair<std::string, std::vector<MaterialValue>>> effects;  // effect file -> values
    std::vector<SourcePos> effectPos;                                         // where each effect file is named
    std::vector<std::pair<std::string, int>> samples;                         // target -> samples a pixel
    std::optional<float> lodPixelError;                                       // PipelineDesc::lodPixelError
};

struct PipelineDesc {
    std::string path;
    std::vector<TargetDesc> targets;
    std::vector<PassDesc> passes;
    std::string output;  // target shown on screen / written to the PNG
    SourcePos outputPos;
    bool computeByDefault = false;  // post passes without their own `form` dispatch compute
    bool postFormAuto = true;       // `post_form: auto` (the default): the renderer picks (method_choice.hpp)
    LightingDesc lighting;
    // Every opaque scene pass preceded by a depth pre-pass of its objects (their depth-only variants; tessellated
    // objects excepted, see Renderer::runScenePass), then
    // shaded with `lequal`: each pixel's lighting runs once, for the price of drawing the geometry twice.
    // Levels of detail (engine/render render_world.hpp, asset/mesh_lod.hpp): a mesh is drawn at its coarsest level
    // whose error on screen stays within this many pixels; 0 (the default): always whole.
    float lodPixelError = 0.0f;
    bool depthPrepass = false;
    bool depthPrepassAuto = true;  // `depth_prepass: auto` (the default): the renderer picks (method_choice.hpp)
    std::vector<std::pair<std::string, bool>> switches;  // named on/off switches that passes' enabled_if refer to
    // Temporal anti-aliasing (`jitter_if: taa`): while that switch is on, the main camera's projection moves by a
    // sub-pixel offset each frame (Halton 2,3 over kJitterSamples frames) and every pass's frame block carries the
    // last frame's view-projection; empty: never jittered.
    std::string jitterIf;
    SourcePos jitterPos;
    std::vector<QualityPreset> quality;                   // presets besides "high" (the file as it is)
    [[nodiscard]] const QualityPreset* preset(const std::string& name) const;
    [[nodiscard]] bool switchOn(const std::string& name) const;
    void setSwitch(const std::string& name, bool on);
    [[nodiscard]] const TargetDesc* target(const std::string& name) const;
};

[[nodiscard]] Result<PipelineDesc> parsePipeline(const Node& root);
[[nodiscard]] Result<PipelineDesc> loadPipeline(const std::string& path, const asset::AssetRoots& roots);

}  // namespace tessera::describe

namespace tessera {
template <>
struct EnumNames<describe::TargetFormat> {
    static constexpr std::array<std::string_view, 5> kNames{"rgba8", "rgba16f", "rgba32f", "r32f", "depth"};
};
template <>
struct EnumNames<describe::PassType> {
    static constexpr std::array<std::string_view, 5> kNames{"shadows", "scene", "post", "copy", "ui"};
};
template <>
struct EnumNames<describe::LightingDesc::Method> {
    static constexpr std::array<std::string_view, 3> kNames{"auto", "reference", "clustered"};
};
template <>
struct EnumNames<describe::PassDesc::Form> {
    static constexpr std::array<std::string_view, 3> kNames{"auto", "fragment", "compute"};
};
}  // namespace tessera
