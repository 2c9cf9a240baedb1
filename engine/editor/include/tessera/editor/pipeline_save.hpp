#pragma once
// Writing the editor's pipeline changes back into the pipeline file: its switches (bloom, dof, fxaa, ...) and
// the values of its post passes' parameters (`parameters:` of a pass). Only the changed values' text changes
// (describe/yaml_edit.hpp); comments and layout stay. The patched text is parsed as a pipeline again and
// every value compared with what was meant before anything is written, atomically.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tessera/core/result.hpp"
#include "tessera/describe/effect_desc.hpp"
#include "tessera/describe/pipeline_desc.hpp"

namespace tessera::editor {

struct PostValue {
    std::size_t pass = 0;               // index into the pipeline's passes (as the file lists them)
    describe::ParameterDesc parameter;  // its effect's declaration (type, array size, default)
    std::vector<float> values;
};

struct PipelineValues {
    std::vector<std::pair<std::string, bool>> switches;
    std::vector<PostValue> post;
};

// What differs in `live` from `file` (the pipeline as its file says): switches set otherwise, post values
// other than the file's (or, where the file gives none, the effect's default).
[[nodiscard]] PipelineValues pipelineChanges(const describe::PipelineDesc& file, const PipelineValues& live);

// The text of the pipeline file with `changes` written in.
[[nodiscard]] Result<std::string> patchPipeline(std::string_view text, const std::string& displayPath, const PipelineValues& changes);

// patchPipeline on the file at `path` (read now), checked, then written atomically. Errors leave it as it was.
[[nodiscard]] Diagnostics savePipeline(const std::string& path, const std::string& displayPath, const PipelineValues& changes);

}  // namespace tessera::editor
