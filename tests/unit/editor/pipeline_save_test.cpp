// Saving the editor's pipeline changes (editor/pipeline_save.hpp): switches and post values read back as set,
// comments and untouched lines stay, and only what differs from the file is written.
#include <gtest/gtest.h>

#include "tessera/core/text.hpp"
#include "tessera/describe/document.hpp"
#include "tessera/editor/pipeline_save.hpp"

using namespace tessera;
using namespace tessera::editor;

namespace {

describe::PipelineDesc parse(const std::string& text) {
    auto root = describe::parseDocument("test.pipeline.yaml", text);
    EXPECT_TRUE(root) << root.diagnostics().str();
    auto p = root ? describe::parsePipeline(*root) : Result<describe::PipelineDesc>(root.diagnostics());
    EXPECT_TRUE(p) << p.diagnostics().str();
    return p ? p.take() : describe::PipelineDesc{};
}

describe::ParameterDesc floatParameter(const std::string& name, float fallback) {
    describe::ParameterDesc p;
    p.name = name;
    p.type = describe::ParamType::Float;
    p.defaultValue = {fallback};
    return p;
}

TEST(PipelineSave, TheShippedPipelineTakesSwitchesAndPostValuesAndKeepsItsComments) {
    const std::string original = readTextFile("data/pipelines/forward.pipeline.yaml").value_or("");
    ASSERT_FALSE(original.empty());
    const describe::PipelineDesc file = parse(original);
    std::size_t threshold = 0, tonemap = 0;
    for (std::size_t i = 0; i < file.passes.size(); ++i) {
        if (file.passes[i].name == "bloom threshold") threshold = i;
        if (file.passes[i].name == "tonemap") tonemap = i;
    }
    ASSERT_GT(threshold, 0u);
    ASSERT_GT(tonemap, 0u);
    // What the editor has live: bloom off, FXAA on, the threshold raised; dof and the exposure as in the file.
    PipelineValues live;
    live.switches = {{"bloom", false}, {"dof", true}, {"fxaa", true}};
    live.post = {{threshold, floatParameter("threshold", 1.0f), {1.25f}}, {tonemap, floatParameter("ev100", 0.0f), {-0.263f}},
                 {tonemap, floatParameter("whitePoint", 11.2f), {11.2f}}};
    const PipelineValues changes = pipelineChanges(file, live);
    ASSERT_EQ(changes.switches.size(), 2u) << "dof is as the file has it";
    ASSERT_EQ(changes.post.size(), 1u) << "the exposure is the file's, the white point the effect's default";
    EXPECT_EQ(changes.post[0].parameter.name, "threshold");
    auto patched = patchPipeline(original, "data/pipelines/forward.pipeline.yaml", changes);
    ASSERT_TRUE(patched) << patched.diagnostics().str();
    const describe::PipelineDesc saved = parse(*patched);
    EXPECT_FALSE(saved.switchOn("bloom"));
    EXPECT_TRUE(saved.switchOn("dof"));
    EXPECT_TRUE(saved.switchOn("fxaa"));
    ASSERT_EQ(saved.passes.size(), file.passes.size());
    bool found = false;
    for (const describe::MaterialValue& v : saved.passes[threshold].parameters)
        if (v.name == "threshold") found = v.values == std::vector<float>{1.25f};
    EXPECT_TRUE(found);
    // Every comment line and the tone map's trailing comments stay; the rest of the file is as it was.
    for (const char* kept : {"# EV100 log2(1 / 1.2): radiance 1 exposes to 1", "# or neutral (Khronos PBR Neutral), agx"})
        EXPECT_NE(patched->find(kept), std::string::npos) << kept;
    EXPECT_EQ(patched->size(), original.size() + 1) << "true -> false, false -> true, 1.0 -> 1.25: one byte longer\n" << *patched;
    // Nothing left to save against the saved file.
    EXPECT_TRUE(pipelineChanges(saved, live).switches.empty());
    EXPECT_TRUE(pipelineChanges(saved, live).post.empty());
}

TEST(PipelineSave, AValueForAPassWithoutParametersAndAMissingSwitchesMapAreInserted) {
    const std::string original =
        "schema: pipeline/1\n"
        "# a pipeline with no switches yet\n"
        "targets:\n"
        "  hdr: {format: rgba16f, depth: true}\n"
        "  ldr: {format: rgba8}\n"
        "passes:\n"
        "  - {type: scene, queue: opaque, target: hdr, clear: [0, 0, 0, 1]}\n"
        "  - type: post\n"
        "    name: tonemap   # the only post pass\n"
        "    effect: data/effects/tonemap.effect.yaml\n"
        "    inputs: {sceneColor: hdr}\n"
        "    output: ldr\n"
        "output: ldr\n";
    PipelineValues changes;
    changes.switches = {{"bloom", false}};
    changes.post = {{1, floatParameter("ev100", 0.0f), {0.5f}}};
    auto patched = patchPipeline(original, "test.pipeline.yaml", changes);
    ASSERT_TRUE(patched) << patched.diagnostics().str();
    const describe::PipelineDesc saved = parse(*patched);
    EXPECT_FALSE(saved.switchOn("bloom"));
    ASSERT_EQ(saved.passes.size(), 2u);
    ASSERT_EQ(saved.passes[1].parameters.size(), 1u) << *patched;
    EXPECT_EQ(saved.passes[1].parameters[0].values, std::vector<float>{0.5f});
    EXPECT_NE(patched->find("# a pipeline with no switches yet"), std::string::npos);
    EXPECT_NE(patched->find("name: tonemap   # the only post pass"), std::string::npos) << *patched;
    // A pass that is not there is refused, and nothing comes back to write.
    changes.post = {{7, floatParameter("ev100", 0.0f), {0.5f}}};
    EXPECT_FALSE(patchPipeline(original, "test.pipeline.yaml", changes));
}

}  // namespace
