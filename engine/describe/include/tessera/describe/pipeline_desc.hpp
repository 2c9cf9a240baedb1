#pragma once
// The pipeline file: render targets and the ordered list of passes.
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/asset/asset_roots.hpp"
#include "tessera/describe/document.hpp"
#include "tessera/describe/material_desc.hpp"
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
    // copy: `from` target into `target` (colour into colour, depth into depth). The last copied depth is what
    // effects read as `tessera_sceneDepth` (water thickness, soft particles).
    std::string from;
    // post
    std::string effect;
    std::vector<std::pair<std::string, std::string>> inputs;  // sampler parameter -> target name ("name.depth" for depth)
    std::vector<MaterialValue> parameters;
    std::vector<AxisChoice> axes;  // the effect's permutation axes this pass picks (`axes:`), checked when it is built
    std::string enabledIf;  // a pipeline switch (see PipelineDesc::switches); empty: always on
    std::string bypass;     // when disabled: copy this input's target to the output instead (keeps the chain whole)
    enum class Form { Default, Fragment, Compute } form = Form::Default;  // `auto` (the pipeline's post_form), fragment, compute
};

struct PipelineDesc {
    std::string path;
    std::vector<TargetDesc> targets;
    std::vector<PassDesc> passes;
    std::string output;  // target shown on screen / written to the PNG
    SourcePos outputPos;
    bool computeByDefault = false;  // post passes without their own `form` dispatch compute
    bool postFormAuto = true;       // `post_form: auto` (the default): the renderer picks (method_choice.hpp)
    std::vector<std::pair<std::string, bool>> switches;  // named on/off switches that passes' enabled_if refer to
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
struct EnumNames<describe::PassDesc::Form> {
    static constexpr std::array<std::string_view, 3> kNames{"auto", "fragment", "compute"};
};
}  // namespace tessera
