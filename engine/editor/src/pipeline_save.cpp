#include "tessera/editor/pipeline_save.hpp"

#include <algorithm>

#include "tessera/core/text.hpp"
#include "tessera/describe/document.hpp"
#include "tessera/describe/yaml_edit.hpp"
#include "tessera/describe/yaml_patch.hpp"

namespace tessera::editor {

namespace {

const std::vector<float>* fileValue(const describe::PipelineDesc& file, std::size_t pass, const std::string& name) {
    if (pass >= file.passes.size()) return nullptr;
    for (const describe::MaterialValue& v : file.passes[pass].parameters)
        if (v.name == name) return &v.values;
    return nullptr;
}

}  // namespace

PipelineValues pipelineChanges(const describe::PipelineDesc& file, const PipelineValues& live) {
    PipelineValues out;
    for (const auto& [name, on] : live.switches)
        if (file.switchOn(name) != on) out.switches.emplace_back(name, on);
    for (const PostValue& v : live.post) {
        const std::vector<float>* saved = fileValue(file, v.pass, v.parameter.name);
        if (v.values != (saved ? *saved : v.parameter.defaultValue)) out.post.push_back(v);
    }
    return out;
}

Result<std::string> patchPipeline(std::string_view text, const std::string& displayPath, const PipelineValues& changes) {
    auto editor = describe::YamlEditor::open(displayPath, std::string(text));
    if (!editor) return editor.diagnostics();
    Diagnostics d;
    for (const auto& [name, on] : changes.switches) d.append(editor->set("switches." + name, on ? "true" : "false"));
    for (const PostValue& v : changes.post)
        d.append(editor->set("passes[" + std::to_string(v.pass) + "].parameters." + v.parameter.name, describe::formatParameterValue(v.parameter, v.values).text));
    if (d.hasErrors()) return d;
    // Read back as a pipeline: every switch and value as meant.
    auto root = describe::parseDocument(displayPath, editor->text());
    auto parsed = root ? describe::parsePipeline(*root) : Result<describe::PipelineDesc>(root.diagnostics());
    if (!parsed) {
        for (const Diagnostic& diag : parsed.diagnostics().items()) d.add(diag);
        d.error({displayPath}, "the saved pipeline would not load; nothing was written");
        return d;
    }
    for (const auto& [name, on] : changes.switches)
        if (parsed->switchOn(name) != on) d.error({displayPath}, "switch '" + name + "' would not read back as set; nothing was written");
    for (const PostValue& v : changes.post) {
        const std::vector<float>* read = fileValue(*parsed, v.pass, v.parameter.name);
        if (!read || *read != v.values)
            d.error({displayPath}, "'" + v.parameter.name + "' of pass " + std::to_string(v.pass) + " would not read back as edited; nothing was written");
    }
    if (d.hasErrors()) return d;
    return editor->text();
}

Diagnostics savePipeline(const std::string& path, const std::string& displayPath, const PipelineValues& changes) {
    Diagnostics d;
    const auto text = readTextFile(path);
    if (!text) {
        d.error({displayPath}, "cannot read the pipeline file to save into it");
        return d;
    }
    auto patched = patchPipeline(*text, displayPath, changes);
    if (!patched) return patched.diagnostics();
    if (!writeFileAtomically(path, *patched)) d.error({displayPath}, "cannot write the pipeline file");
    return d;
}

}  // namespace tessera::editor
