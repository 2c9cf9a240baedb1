// Pipeline descriptors: targets, passes and the references between them.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "descriptor_test_support.hpp"
#include "tessera/describe/pipeline_desc.hpp"

namespace tessera::describe {
namespace {

using test::document;
using test::failureOf;
using test::firstError;

// Pass maps start at 6:5 and 7:5; the final output value is at 11:9.
std::string pipeline(const std::string& sceneTarget, const std::string& input, const std::string& output) {
    return "schema: pipeline/1\n"
           "targets:\n"
           "  hdr: {format: rgba16f, depth: true}\n"
           "  ldr: {format: rgba8, scale: 0.5}\n"
           "passes:\n"
           "  - {type: scene, target: " + sceneTarget + "}\n"
           "  - type: post\n"
           "    effect: e.effect.yaml\n"
           "    inputs: {color: " + input + ", depth: hdr.depth}\n"
           "    output: ldr\n"
           "output: " + output + "\n";
}

Diagnostics errorsOf(const std::string& text) { return failureOf(parsePipeline(document("p.pipeline.yaml", text))); }

TEST(PipelineDesc, ValidReferencesParse) {
    auto p = parsePipeline(document("p.pipeline.yaml", pipeline("hdr", "hdr", "ldr")));
    ASSERT_TRUE(p) << p.diagnostics().str();
    ASSERT_EQ(p->targets.size(), 2u);
    EXPECT_TRUE(p->targets[0].depth);
    EXPECT_EQ(p->targets[1].format, TargetFormat::Rgba8);
    EXPECT_EQ(p->targets[1].scale, 0.5f);
    ASSERT_EQ(p->passes.size(), 2u);
    EXPECT_EQ(p->passes[1].type, PassType::Post);
    EXPECT_EQ(p->passes[1].target, "ldr");  // `output` of a post pass is its target
    ASSERT_EQ(p->passes[1].inputs.size(), 2u);
    EXPECT_EQ(p->passes[1].inputs[1], (std::pair<std::string, std::string>{"depth", "hdr.depth"}));
    EXPECT_EQ(p->output, "ldr");
    EXPECT_EQ(p->outputPos.str(), "p.pipeline.yaml:11:9");
}

// Quality presets: switches and effect values over the file's own settings ("high"), every name checked.
TEST(PipelineDesc, QualityPresetsParseAndNameOnlyDeclaredSwitches) {
    const std::string base = pipeline("hdr", "hdr", "ldr") + "switches: {dof: true}\n";
    auto p = parsePipeline(document("p.pipeline.yaml", base + "quality:\n  low:\n    switches: {dof: false}\n"
                                                              "    effects: {data/effects/terrain.effect.yaml: {tessMode: 1, tessDistances: [5, 60, 1, 12]}}\n"));
    ASSERT_TRUE(p) << p.diagnostics().str();
    ASSERT_EQ(p->quality.size(), 1u);
    const QualityPreset* low = p->preset("low");
    ASSERT_NE(low, nullptr);
    EXPECT_EQ(p->preset("high"), nullptr) << "high is the file itself";
    EXPECT_EQ(low->switches, (std::vector<std::pair<std::string, bool>>{{"dof", false}}));
    ASSERT_EQ(low->effects.size(), 1u);
    EXPECT_EQ(low->effects[0].first, "data/effects/terrain.effect.yaml");
    ASSERT_EQ(low->effects[0].second.size(), 2u);
    EXPECT_EQ(low->effects[0].second[1].values, (std::vector<float>{5, 60, 1, 12}));
    auto d = errorsOf(base + "quality:\n  low: {switches: {bloom: false}}\n");
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(firstError(d), "p.pipeline.yaml:14:3: error: quality preset 'low' sets switch 'bloom', which is not one of the pipeline's switches");
    d = errorsOf(base + "quality:\n  high: {switches: {dof: false}}\n");
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(firstError(d), "p.pipeline.yaml:14:3: error: 'high' is the pipeline as the file says; name the other presets (low, ...)");
    // Samples a pixel per target: only declared colour targets, only 1, 2, 4 or 8.
    auto sampled = parsePipeline(document("p.pipeline.yaml", base + "quality:\n  low: {samples: {hdr: 2}}\n"));
    ASSERT_TRUE(sampled) << sampled.diagnostics().str();
    EXPECT_EQ(sampled->preset("low")->samples, (std::vector<std::pair<std::string, int>>{{"hdr", 2}}));
    d = errorsOf(base + "quality:\n  low: {samples: {hrd: 1}}\n");
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(firstError(d), "p.pipeline.yaml:14:3: error: quality preset 'low' sets the samples of 'hrd', which is not one of the pipeline's targets");
    d = errorsOf(base + "quality:\n  low: {samples: {hdr: 3}}\n");
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(firstError(d), "p.pipeline.yaml:14:24: error: samples must be 1, 2, 4 or 8");
}

TEST(PipelineDesc, PassNamingAnUnknownTarget) {
    const auto d = errorsOf(pipeline("hdrr", "hdr", "ldr"));
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(firstError(d), "p.pipeline.yaml:6:5: error: pass names unknown target 'hdrr'");
}

TEST(PipelineDesc, InputNamingAnUnknownTarget) {
    const auto d = errorsOf(pipeline("hdr", "bloom.depth", "ldr"));
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(firstError(d), "p.pipeline.yaml:7:5: error: input 'color' names unknown target 'bloom.depth'");
}

TEST(PipelineDesc, OutputNamingAnUnknownTarget) {
    const auto d = errorsOf(pipeline("hdr", "hdr", "screen"));
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(firstError(d), "p.pipeline.yaml:11:9: error: output names unknown target 'screen'");
}

TEST(PipelineDesc, AllUnknownReferencesAreReported) {
    const auto d = errorsOf(pipeline("a", "b", "c"));
    ASSERT_EQ(d.size(), 3u) << d.str();
    EXPECT_EQ(d.items()[0].message, "pass names unknown target 'a'");
    EXPECT_EQ(d.items()[1].message, "input 'color' names unknown target 'b'");
    EXPECT_EQ(d.items()[2].message, "output names unknown target 'c'");
}

TEST(PipelineDesc, TargetValues) {
    const auto d = errorsOf("schema: pipeline/1\ntargets:\n  a: {format: rgb8, scale: 5, mips: 0}\npasses: []\noutput: a\n");
    ASSERT_EQ(d.size(), 3u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "p.pipeline.yaml:3:15: error: unknown target format 'rgb8' (expected: rgba8, rgba16f, rgba32f, r32f, depth)");
    EXPECT_EQ(d.items()[1].str(), "p.pipeline.yaml:3:28: error: target scale must be in (0, 4]");
    EXPECT_EQ(d.items()[2].str(), "p.pipeline.yaml:3:37: error: mips must be between 1 and 12");
}

TEST(PipelineDesc, TargetSamples) {
    const auto d = errorsOf("schema: pipeline/1\ntargets:\n  a: {samples: 3}\n  b: {format: depth, samples: 4}\n  c: {mips: 4, samples: 2}\n"
                            "passes: []\noutput: a\n");
    ASSERT_EQ(d.size(), 3u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "p.pipeline.yaml:3:16: error: samples must be 1, 2, 4 or 8");
    EXPECT_EQ(d.items()[1].message, "a depth-only target is not multisampled (give its colour target samples)");
    EXPECT_EQ(d.items()[2].message, "a multisampled target has one mip level");
    auto fine = parsePipeline(test::document("p.pipeline.yaml", "schema: pipeline/1\ntargets:\n  a: {depth: true, samples: 8}\npasses: []\noutput: a\n"));
    ASSERT_TRUE(fine) << fine.diagnostics().str();
    EXPECT_EQ(fine->targets[0].samples, 8);
}

TEST(PipelineDesc, PostPassNeedsEffectAndTarget) {
    const auto d = errorsOf("schema: pipeline/1\ntargets: {a: {}}\npasses:\n  - {type: post, nmae: x}\noutput: a\n");
    ASSERT_EQ(d.size(), 3u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "p.pipeline.yaml:4:5: error: scene and post passes need a target ('target' or 'output')");
    EXPECT_EQ(d.items()[1].str(), "p.pipeline.yaml:4:5: error: a post pass needs an 'effect'");
    EXPECT_EQ(d.items()[2].str(), "p.pipeline.yaml:4:18: error: unknown key 'nmae' in pass (did you mean 'name'?)");
}

TEST(PipelineDesc, MissingPassesAndOutput) {
    const auto d = errorsOf("schema: pipeline/1\ntargets: {a: {}}\n");
    ASSERT_EQ(d.size(), 2u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "p.pipeline.yaml:1:1: error: pipeline is missing the required key 'passes'");
    EXPECT_EQ(d.items()[1].str(), "p.pipeline.yaml:1:1: error: pipeline is missing the required key 'output'");
}

TEST(PipelineDesc, ForwardPipelineLoadsFromTheProject) {
    auto p = loadPipeline("data/pipelines/forward.pipeline.yaml", asset::AssetRoots(std::filesystem::current_path().string()));
    ASSERT_TRUE(p) << p.diagnostics().str();
    EXPECT_EQ(p->output, "aa");  // FXAA's target, read as its input while its switch is off
    ASSERT_NE(p->target("hdr"), nullptr);
    EXPECT_EQ(p->target("hdr")->format, TargetFormat::Rgba16f);
    ASSERT_EQ(p->passes.size(), 30u);
    auto pass = [&](const std::string& name) -> const PassDesc& {
        for (const PassDesc& q : p->passes)
            if (q.name == name) return q;
        ADD_FAILURE() << "no pass '" << name << "'";
        return p->passes[0];
    };
    EXPECT_EQ(p->passes[1].clearColor.value_or(glm::vec4(0)), glm::vec4(0.46f, 0.62f, 0.80f, 1.0f));
    EXPECT_TRUE(p->passes[1].clearDepth);
    EXPECT_EQ(p->passes[1].gbuffer, (std::vector<std::string>{"gbuffer0", "gbuffer1", "gbuffer2"}));
    EXPECT_EQ(p->passes[1].gbufferIf, "deferred");
    EXPECT_FALSE(p->switchOn("deferred")) << "deferred shading is chosen by measurement, per quality preset";
    EXPECT_EQ(p->passes[2].effect, "data/effects/deferred_lighting.effect.yaml");
    EXPECT_EQ(p->passes[2].form, PassDesc::Form::Compute);
    EXPECT_EQ(p->passes[3].effect, "data/effects/sky.effect.yaml");
    EXPECT_EQ(p->passes[3].target, "hdr");
    EXPECT_EQ(p->passes[4].type, PassType::Copy);
    EXPECT_EQ(p->passes[4].from, "hdr");
    // Transmission's view of the opaque scene: a colour copy with mips, just before the transparent queue.
    EXPECT_EQ(pass("copy colour").type, PassType::Copy);
    EXPECT_EQ(pass("copy colour").target, "scene_color");
    ASSERT_NE(p->target("scene_color"), nullptr);
    EXPECT_EQ(p->target("scene_color")->mips, 12);
    EXPECT_TRUE(p->postFormAuto);
    // Temporal AA: off by default, the camera jittered while it is on, the resolve of the tone-mapped image kept as
    // the next frame's history, FXAA reading the resolve (its bypass while off).
    EXPECT_FALSE(p->switchOn("taa"));
    EXPECT_EQ(p->jitterIf, "taa");
    EXPECT_EQ(pass("temporal anti-aliasing").inputs.front(), (std::pair<std::string, std::string>{"sceneColor", "ldr"}));
    EXPECT_EQ(pass("keep history").from, "taa");
    EXPECT_TRUE(pass("motion").motion);
    EXPECT_EQ(pass("motion").enabledIf, "taa");
    EXPECT_EQ(pass("keep history").enabledIf, "taa");
    EXPECT_TRUE(pass("keep history").swap);
    EXPECT_EQ(pass("fxaa").inputs.front().second, "resolved");
    ASSERT_NE(p->preset("taa"), nullptr);
    EXPECT_TRUE(p->switchOn("bloom"));
    EXPECT_TRUE(p->switchOn("dof"));
    EXPECT_FALSE(p->switchOn("fxaa"));
    ASSERT_NE(p->preset("low"), nullptr) << "the game's preset for software renderers";
    EXPECT_EQ(p->target("hdr")->samples, 4) << "the scene target is multisampled by default";
    EXPECT_EQ(p->lodPixelError, 0.0f) << "the goldens' preset draws meshes whole";
    EXPECT_EQ(p->preset("low")->lodPixelError, 1.0f);
    ASSERT_EQ(p->preset("low")->samples.size(), 1u);
    EXPECT_EQ(p->preset("low")->samples[0], (std::pair<std::string, int>{"hdr", 1}));
    EXPECT_TRUE(p->switchOn("ao"));
    EXPECT_TRUE(p->switchOn("fog"));
    EXPECT_EQ(pass("fog").target, "hdr");
    EXPECT_EQ(pass("apply ambient occlusion").target, "hdr");
    EXPECT_EQ(pass("depth of field").effect, "data/effects/dof_half.effect.yaml") << "the half-resolution gather is the default";
    EXPECT_EQ(pass("depth of field").target, "dof_half");
    EXPECT_EQ(p->target("dof_half")->scale, 0.5f);
    EXPECT_EQ(pass("depth of field composite").target, "dof");
    const PassDesc& tonemap = pass("tonemap");
    EXPECT_EQ(tonemap.effect, "data/effects/tonemap.effect.yaml");
    ASSERT_EQ(tonemap.parameters.size(), 1u);
    EXPECT_EQ(tonemap.parameters[0].values, std::vector<float>{-0.263f});
    ASSERT_EQ(tonemap.axes.size(), 1u);
    EXPECT_EQ(tonemap.axes[0].name, "TONEMAP");
    EXPECT_EQ(tonemap.axes[0].value, "aces");
    // The position points at the value in the file: the line of "axes: {TONEMAP: aces}".
    std::ifstream file("data/pipelines/forward.pipeline.yaml");
    int line = 0, axesLine = 0;
    for (std::string text; std::getline(file, text) && !axesLine;) {
        ++line;
        if (text.find("axes: {TONEMAP: aces}") != std::string::npos) axesLine = line;
    }
    EXPECT_EQ(tonemap.axes[0].valuePos.line, axesLine);
    const PassDesc& composite = pass("bloom composite");
    EXPECT_EQ(composite.enabledIf, "bloom");
    EXPECT_EQ(composite.bypass, "sceneColor");
}

}  // namespace
}  // namespace tessera::describe

namespace tessera::describe {
namespace {

Result<PipelineDesc> parseText(const std::string& text) {
    auto doc = describe::parseDocument("p.pipeline.yaml", text);
    if (!doc) return std::move(doc.diagnostics());
    return parsePipeline(*doc);
}

TEST(PipelineDesc, EnabledIfMustNameAPipelineSwitch) {
    auto p = parseText("schema: pipeline/1\ntargets: {a: {}, b: {}}\nswitches: {bloom: true}\npasses:\n"
                       "  - {type: post, effect: e.yaml, inputs: {x: a}, output: b, enabled_if: blom}\noutput: b\n");
    ASSERT_FALSE(p.ok());
    EXPECT_EQ(p.diagnostics().items()[0].str(), "p.pipeline.yaml:5:5: error: enabled_if names 'blom', which is not one of the pipeline's switches");
}

TEST(PipelineDesc, JitterIfMustNameAPipelineSwitch) {
    auto p = parseText("schema: pipeline/1\ntargets: {a: {}}\nswitches: {taa: true}\njitter_if: tAA\npasses:\n  - {type: scene, queue: opaque, target: a}\noutput: a\n");
    ASSERT_FALSE(p.ok());
    EXPECT_EQ(p.diagnostics().items()[0].str(), "p.pipeline.yaml:4:12: error: jitter_if names 'tAA', which is not one of the pipeline's switches");
    auto good = parseText("schema: pipeline/1\ntargets: {a: {}}\nswitches: {taa: true}\njitter_if: taa\npasses:\n  - {type: scene, queue: opaque, target: a}\noutput: a\n");
    ASSERT_TRUE(good.ok()) << good.diagnostics().str();
    EXPECT_EQ(good->jitterIf, "taa");
}

TEST(PipelineDesc, ASwapIsBetweenTwoColourTargetsOfOneKind) {
    auto bad = parseText("schema: pipeline/1\ntargets: {a: {format: rgba16f}, b: {format: rgba8}}\npasses:\n"
                         "  - {type: copy, from: a, target: b, swap: true}\n  - {type: post, effect: e.yaml, inputs: {x: a}, output: b, swap: true}\noutput: b\n");
    ASSERT_FALSE(bad.ok());
    ASSERT_EQ(bad.diagnostics().items().size(), 2u) << bad.diagnostics().str();
    EXPECT_EQ(bad.diagnostics().items()[0].str(), "p.pipeline.yaml:5:67: error: swap is for copy passes (the two targets trade their images)");
    EXPECT_EQ(bad.diagnostics().items()[1].str(),
              "p.pipeline.yaml:4:5: error: swap trades the images of 'a' and 'b': they need one format, scale, sample count and mip count, and no depth");
    auto good = parseText("schema: pipeline/1\ntargets: {a: {format: rgba16f}, b: {format: rgba16f}}\npasses:\n  - {type: copy, from: a, target: b, swap: true}\noutput: b\n");
    ASSERT_TRUE(good.ok()) << good.diagnostics().str();
    EXPECT_TRUE(good->passes[0].swap);
}

TEST(PipelineDesc, GbufferTargetsAreCheckedWhereTheyAreNamed) {
    auto p = parseText("schema: pipeline/1\ntargets: {a: {depth: true}, g: {}, ms: {samples: 4}, d: {format: depth}, half: {scale: 0.5}}\n"
                       "switches: {deferred: true}\npasses:\n"
                       "  - {type: scene, target: a, gbuffer: [g, nope, ms, d, half], gbuffer_if: deferd}\n"
                       "  - {type: post, effect: e.yaml, inputs: {x: a}, output: g, gbuffer: [g]}\n"
                       "  - {type: scene, target: a, gbuffer: []}\n"
                       "  - {type: scene, target: a, gbuffer_if: deferred}\noutput: a\n");
    ASSERT_FALSE(p.ok());
    const Diagnostics& d = p.diagnostics();
    EXPECT_TRUE(d.contains("p.pipeline.yaml:5:5: error: gbuffer_if names 'deferd', which is not one of the pipeline's switches")) << d.str();
    EXPECT_TRUE(d.contains("p.pipeline.yaml:5:5: error: gbuffer names unknown target 'nope'")) << d.str();
    EXPECT_TRUE(d.contains("p.pipeline.yaml:5:5: error: G-buffer target 'ms' is multisampled: the lighting reads one sample per pixel (samples: 1)")) << d.str();
    EXPECT_TRUE(d.contains("p.pipeline.yaml:5:5: error: G-buffer target 'd' is depth only: it needs a colour format")) << d.str();
    EXPECT_TRUE(d.contains("p.pipeline.yaml:5:5: error: G-buffer target 'half' has another scale than 'a': they are drawn together")) << d.str();
    EXPECT_TRUE(d.contains("p.pipeline.yaml:6:70: error: gbuffer is for scene passes")) << d.str();
    EXPECT_TRUE(d.contains("p.pipeline.yaml:7:39: error: gbuffer lists the G-buffer's targets: [name, ...]")) << d.str();
    EXPECT_TRUE(d.contains("p.pipeline.yaml:8:42: error: gbuffer_if without a gbuffer")) << d.str();
    EXPECT_FALSE(d.contains("'g'")) << d.str();
    auto fine = parseText("schema: pipeline/1\ntargets: {a: {depth: true}, g: {format: rgba16f}, h: {format: rgba16f}, k: {format: rgba32f}}\npasses:\n"
                          "  - {type: scene, target: a, gbuffer: [g, h, k]}\noutput: a\n");
    ASSERT_TRUE(fine) << fine.diagnostics().str();
    EXPECT_EQ(fine->passes[0].gbuffer, (std::vector<std::string>{"g", "h", "k"}));
    EXPECT_TRUE(fine->passes[0].gbufferIf.empty());
}

// Hostile input #15: too few, repeated or 8-bit G-buffer targets were accepted and drew deferred PBR black.
TEST(PipelineDesc, AGbufferIsThreeDistinctHalfFloatTargetsBesideThePassTarget) {
    auto p = parseText("schema: pipeline/1\ntargets: {a: {depth: true}, g: {format: rgba16f}, h: {format: rgba16f}, b: {format: rgba8}}\npasses:\n"
                       "  - {type: scene, target: a, gbuffer: [g, h]}\n"
                       "  - {type: scene, target: a, gbuffer: [g, g, h]}\n"
                       "  - {type: scene, target: a, gbuffer: [g, h, a]}\n"
                       "  - {type: scene, target: a, gbuffer: [g, h, b]}\noutput: a\n");
    ASSERT_FALSE(p.ok());
    const Diagnostics& d = p.diagnostics();
    EXPECT_TRUE(d.contains("p.pipeline.yaml:4:5: error: a G-buffer is three targets")) << d.str();
    EXPECT_TRUE(d.contains("this one lists 2")) << d.str();
    EXPECT_TRUE(d.contains("p.pipeline.yaml:5:5: error: gbuffer names 'g' twice: each G-buffer target is an attachment of its own")) << d.str();
    EXPECT_TRUE(d.contains("p.pipeline.yaml:6:5: error: gbuffer names the pass's own target 'a': the G-buffer is drawn beside it")) << d.str();
    EXPECT_TRUE(d.contains("p.pipeline.yaml:7:5: error: G-buffer target 'b' is rgba8: it holds signed normals and linear colour in four channels (rgba16f or rgba32f)"))
        << d.str();
}

// Hostile input #16: a preset's misspelt effect path was ignored, tessMode 7 applied, and validate never looked.
TEST(PipelineDesc, QualityPresetEffectValuesAreCheckedAgainstTheirEffects) {
    const std::filesystem::path folder = test::freshTempFolder("tessera_preset_test");
    const std::string base = std::filesystem::current_path().string();
    test::writeFile(folder / "p.pipeline.yaml",
                    "schema: pipeline/1\ntargets: {a: {}}\npasses: []\noutput: a\nquality:\n  low:\n    effects:\n"
                    "      data/effects/terain.effect.yaml: {tessMode: 1}\n"
                    "      data/effects/terrain.effect.yaml: {tessMode: 7, tesMode: 1}\n");
    asset::AssetRoots roots(base);
    roots.allowFolderOf((folder / "p.pipeline.yaml").string());
    auto p = loadPipeline((folder / "p.pipeline.yaml").string(), roots);
    ASSERT_FALSE(p.ok());
    const Diagnostics& d = p.diagnostics();
    EXPECT_TRUE(d.contains("p.pipeline.yaml:8:7: error: quality preset 'low' effect 'data/effects/terain.effect.yaml' does not exist")) << d.str();
    EXPECT_TRUE(d.contains("p.pipeline.yaml:9:")) << d.str();
    EXPECT_TRUE(d.contains("tessMode")) << d.str();
    EXPECT_TRUE(d.contains("tesMode")) << d.str();
    // The shipped presets pass.
    auto shipped = loadPipeline("data/pipelines/forward.pipeline.yaml", asset::AssetRoots(base));
    EXPECT_TRUE(shipped.ok()) << shipped.diagnostics().str();
}

TEST(PipelineDesc, LodPixelErrorIsAPixelCountInTheFileOrAPreset) {
    auto p = parseText("schema: pipeline/1\ntargets: {a: {}}\npasses: []\noutput: a\nlod_pixel_error: 1.5\nquality: {low: {lod_pixel_error: 4}}\n");
    ASSERT_TRUE(p) << p.diagnostics().str();
    EXPECT_EQ(p->lodPixelError, 1.5f);
    ASSERT_NE(p->preset("low"), nullptr);
    EXPECT_EQ(p->preset("low")->lodPixelError, 4.0f);
    auto bad = parseText("schema: pipeline/1\ntargets: {a: {}}\npasses: []\noutput: a\nlod_pixel_error: -1\nquality: {low: {lod_pixel_error: 100}}\n");
    ASSERT_FALSE(bad.ok());
    EXPECT_TRUE(bad.diagnostics().contains("p.pipeline.yaml:5:18: error: lod_pixel_error is the error in pixels a level of detail may show: 0 (off) to 64"))
        << bad.diagnostics().str();
    EXPECT_TRUE(bad.diagnostics().contains("p.pipeline.yaml:6:34: error: lod_pixel_error is")) << bad.diagnostics().str();
    auto none = parseText("schema: pipeline/1\ntargets: {a: {}}\npasses: []\noutput: a\n");
    ASSERT_TRUE(none);
    EXPECT_EQ(none->lodPixelError, 0.0f) << "meshes are drawn whole unless the pipeline says otherwise";
}

TEST(PipelineDesc, BypassMustNameAnInputAndCopyNeedsFrom) {
    auto p = parseText("schema: pipeline/1\ntargets: {a: {}, b: {}}\nswitches: {bloom: true}\npasses:\n"
                       "  - {type: post, effect: e.yaml, inputs: {x: a}, output: b, enabled_if: bloom, bypass: y}\n"
                       "  - {type: copy, target: b}\noutput: b\n");
    ASSERT_FALSE(p.ok());
    EXPECT_TRUE(p.diagnostics().contains("p.pipeline.yaml:6:5: error: a copy pass needs 'from' and 'target'")) << p.diagnostics().str();
    EXPECT_TRUE(p.diagnostics().contains("p.pipeline.yaml:5:5: error: bypass names 'y', which is not one of the pass's inputs")) << p.diagnostics().str();
}

TEST(PipelineDesc, PostFormIsAutoUnlessSaid) {
    auto p = parseText("schema: pipeline/1\ntargets: {a: {}}\npost_form: compute\npasses: []\noutput: a\n");
    ASSERT_TRUE(p.ok()) << p.diagnostics().str();
    EXPECT_FALSE(p->postFormAuto);
    EXPECT_TRUE(p->computeByDefault);
    auto q = parseText("schema: pipeline/1\ntargets: {a: {}}\npasses: []\noutput: a\n");
    ASSERT_TRUE(q.ok());
    EXPECT_TRUE(q->postFormAuto);
}

}  // namespace
}  // namespace tessera::describe
