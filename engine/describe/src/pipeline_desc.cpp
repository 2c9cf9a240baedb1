#include "tessera/describe/pipeline_desc.hpp"

#include <algorithm>

#include <filesystem>
#include <set>

#include "tessera/describe/document_resolve.hpp"
#include "tessera/describe/effect_parser.hpp"
#include "tessera/describe/material_desc.hpp"
#include "tessera/describe/schema_reader.hpp"

namespace tessera::describe {


bool PipelineDesc::switchOn(const std::string& name) const {
    for (const auto& [n, on] : switches)
        if (n == name) return on;
    return true;
}

void PipelineDesc::setSwitch(const std::string& name, bool on) {
    for (auto& [n, value] : switches)
        if (n == name) value = on;
}

const TargetDesc* PipelineDesc::target(const std::string& name) const {
    for (const TargetDesc& t : targets)
        if (t.name == name) return &t;
    return nullptr;
}

namespace {

// A mapping of parameter name to numbers (or lists of numbers), typed later against the effect: a post pass's
// `parameters`, a quality preset's values for an effect.
std::vector<MaterialValue> readNumberValues(const Node& map, Diagnostics& d) {
    std::vector<MaterialValue> out;
    for (std::size_t i = 0; i < map.size(); ++i) {
        MaterialValue v{map.keys()[i].text(), map.keys()[i].pos(), {}, {}};
        const Node& value = map.items()[i];
        if (auto f = readFloats(value, value.isSequence() ? value.size() : 1, d)) v.values = *f;
        out.push_back(std::move(v));
    }
    return out;
}

TargetDesc readTarget(const Node& key, const Node& node, Diagnostics& d) {
    TargetDesc t;
    t.name = key.text();
    t.pos = key.pos();
    MapReader r(node, d, "target '" + t.name + "'", {"format", "scale", "depth", "mips", "samples"});
    if (const Node* n = r.optional("format"))
        if (auto e = readEnum<TargetFormat>(*n, "target format", d)) t.format = *e;
    if (const Node* n = r.optional("scale"))
        if (auto v = readNumber(*n, d)) {
            if (*v <= 0.0 || *v > 4.0) d.error(n->pos(), "target scale must be in (0, 4]");
            t.scale = static_cast<float>(*v);
        }
    if (const Node* n = r.optional("depth"))
        if (auto b = readBool(*n, d)) t.depth = *b;
    if (const Node* n = r.optional("mips"))
        if (auto v = readInt(*n, d)) {
            if (*v < 1 || *v > 12) d.error(n->pos(), "mips must be between 1 and 12");
            t.mips = *v;
        }
    if (const Node* n = r.optional("samples"))
        if (auto v = readInt(*n, d)) {
            if (*v != 1 && *v != 2 && *v != 4 && *v != 8) d.error(n->pos(), "samples must be 1, 2, 4 or 8");
            else if (*v > 1 && t.format == TargetFormat::Depth) d.error(n->pos(), "a depth-only target is not multisampled (give its colour target samples)");
            else if (*v > 1 && t.mips > 1) d.error(n->pos(), "a multisampled target has one mip level");
            else t.samples = *v;
        }
    return t;
}

std::optional<float> readLodPixelError(const Node& node, Diagnostics& d) {
    const auto v = readNumber(node, d);
    if (!v) return std::nullopt;
    if (!(*v >= 0.0 && *v <= 64.0)) {
        d.error(node.pos(), "lod_pixel_error is the error in pixels a level of detail may show: 0 (off) to 64");
        return std::nullopt;
    }
    return static_cast<float>(*v);
}

PassDesc readPass(const Node& node, Diagnostics& d) {
    PassDesc p;
    p.pos = node.pos();
    MapReader r(node, d, "pass", {"type", "name", "queue", "target", "from", "clear", "clear_depth", "effect", "inputs", "output", "parameters", "axes", "enabled_if", "bypass", "form", "depth_only", "depth_test", "gbuffer", "gbuffer_if", "motion", "swap"});
    if (const Node* n = r.required("type"))
        if (auto e = readEnum<PassType>(*n, "pass type", d)) p.type = *e;
    if (const Node* n = r.optional("name"))
        if (auto s = readString(*n, d)) p.name = *s;
    if (const Node* n = r.optional("queue"))
        if (auto e = readEnum<Queue>(*n, "queue", d)) p.queue = *e;
    if (const Node* n = r.optional("target"))
        if (auto s = readString(*n, d)) p.target = *s;
    if (const Node* n = r.optional("from"))
        if (auto s = readString(*n, d)) p.from = *s;
    if (const Node* n = r.optional("output"))
        if (auto s = readString(*n, d)) p.target = *s;
    if (const Node* n = r.optional("clear"))
        if (auto v = readFloats(*n, 4, d)) {
            p.clearColor = glm::vec4((*v)[0], (*v)[1], (*v)[2], (*v)[3]);
            p.clearDepth = true;
        }
    if (const Node* n = r.optional("clear_depth"))
        if (auto b = readBool(*n, d)) p.clearDepth = *b;
    if (const Node* n = r.optional("effect"))
        if (auto s = readString(*n, d)) p.effect = *s;
    if (const Node* n = r.optional("inputs")) {
        if (!n->isMap()) d.error(n->pos(), "inputs must map sampler parameters to target names");
        for (std::size_t i = 0; n->isMap() && i < n->size(); ++i)
            if (auto s = readString(n->items()[i], d)) p.inputs.emplace_back(n->keys()[i].text(), *s);
    }
    if (const Node* n = r.optional("parameters")) {
        if (!n->isMap()) d.error(n->pos(), "parameters must be a mapping");
        else p.parameters = readNumberValues(*n, d);
    }
    if (const Node* n = r.optional("axes")) p.axes = readAxisChoices(*n, d);
    if (const Node* n = r.optional("enabled_if"))
        if (auto s = readString(*n, d)) p.enabledIf = *s;
    if (const Node* n = r.optional("bypass"))
        if (auto s = readString(*n, d)) p.bypass = *s;
    if (const Node* n = r.optional("form"))
        if (auto e = readEnum<PassDesc::Form>(*n, "post form", d)) p.form = *e;
    if (const Node* n = r.optional("depth_only"))
        if (auto b = readBool(*n, d)) {
            p.depthOnly = *b;
            if (*b && p.type != PassType::Scene) d.error(n->pos(), "depth_only is for scene passes (a depth pre-pass)");
        }
    if (const Node* n = r.optional("swap"))
        if (auto b = readBool(*n, d)) {
            p.swap = *b;
            if (*b && p.type != PassType::Copy) d.error(n->pos(), "swap is for copy passes (the two targets trade their images)");
        }
    if (const Node* n = r.optional("motion"))
        if (auto b = readBool(*n, d)) {
            p.motion = *b;
            if (*b && p.type != PassType::Scene) d.error(n->pos(), "motion is for scene passes (the objects that moved, drawn with their motion variants)");
        }
    if (const Node* n = r.optional("depth_test"))
        if (auto e = readEnum<DepthTest>(*n, "depth test", d)) {
            p.depthTest = *e;
            if (p.type != PassType::Scene) d.error(n->pos(), "depth_test is for scene passes");
        }
    if (const Node* n = r.optional("gbuffer")) {
        if (!n->isSequence() || n->size() == 0) d.error(n->pos(), "gbuffer lists the G-buffer's targets: [name, ...]");
        for (std::size_t i = 0; n->isSequence() && i < n->size(); ++i)
            if (auto s = readString(n->items()[i], d)) p.gbuffer.push_back(*s);
        if (p.type != PassType::Scene) d.error(n->pos(), "gbuffer is for scene passes");
        if (p.gbuffer.size() > 7) d.error(n->pos(), "a G-buffer has at most 7 targets (8 colour attachments with the pass's target)");
    }
    if (const Node* n = r.optional("gbuffer_if"))
        if (auto s = readString(*n, d)) {
            p.gbufferIf = *s;
            if (p.gbuffer.empty()) d.error(n->pos(), "gbuffer_if without a gbuffer");
        }
    if ((p.type == PassType::Scene || p.type == PassType::Post) && p.target.empty())
        d.error(node.pos(), "scene and post passes need a target ('target' or 'output')");
    if (p.type == PassType::Copy && (p.from.empty() || p.target.empty())) d.error(node.pos(), "a copy pass needs 'from' and 'target'");
    if (p.type == PassType::Post && p.effect.empty()) d.error(node.pos(), "a post pass needs an 'effect'");
    return p;
}

LightingDesc readLighting(const Node& node, Diagnostics& d) {
    LightingDesc l;
    l.pos = node.pos();
    MapReader r(node, d, "lighting", {"method", "clusters", "cluster_capacity", "shadow_budget"});
    if (!r.valid()) return l;
    if (const Node* n = r.optional("method"))
        if (auto e = readEnum<LightingDesc::Method>(*n, "lighting method", d)) l.method = *e;
    if (const Node* n = r.optional("clusters"))
        if (auto v = readFloats(*n, 3, d)) {
            const glm::vec3 g((*v)[0], (*v)[1], (*v)[2]);
            if (g != glm::floor(g) || glm::any(glm::lessThan(g, glm::vec3(1.0f))) || glm::any(glm::greaterThan(g, glm::vec3(64.0f))))
                d.error(n->pos(), "clusters must be three whole numbers from 1 to 64 (tiles across, tiles down, depth slices)");
            else if (g.x * g.y * g.z > 65536.0f)
                d.error(n->pos(), "clusters: " + std::to_string(static_cast<int>(g.x * g.y * g.z)) + " clusters, at most 65536");
            else
                l.grid = glm::ivec3(g);
        }
    if (const Node* n = r.optional("cluster_capacity"))
        if (auto v = readInt(*n, d)) {
            if (*v < 1 || *v > kMaxClusterCapacity) d.error(n->pos(), "cluster_capacity must be from 1 to " + std::to_string(kMaxClusterCapacity));
            else l.capacity = *v;
        }
    if (const Node* n = r.optional("shadow_budget"))
        if (auto v = readInt(*n, d)) {
            if (*v < 0 || *v > kMaxShadowBudget) d.error(n->pos(), "shadow_budget must be from 0 to " + std::to_string(kMaxShadowBudget));
            else l.shadowBudget = *v;
        }
    r.finish();
    return l;
}

}  // namespace

Result<PipelineDesc> parsePipeline(const Node& root) {
    Diagnostics d;
    PipelineDesc p;
    p.path = root.pos().file;
    MapReader r(root, d, "pipeline", {"schema", "description", "targets", "passes", "output", "post_form", "switches", "lighting", "depth_prepass", "quality", "lod_pixel_error", "jitter_if"});
    if (!r.valid()) return d;
    readSchemaVersion(r.optional("schema"), root, "pipeline", kPipelineSchemaVersion, d);
    (void)r.optional("description");
    if (const Node* n = r.optional("post_form"))
        if (auto e = readEnum<PassDesc::Form>(*n, "post form", d)) {
            p.postFormAuto = *e == PassDesc::Form::Default;
            p.computeByDefault = *e == PassDesc::Form::Compute;
        }
    if (const Node* n = r.optional("lighting")) p.lighting = readLighting(*n, d);
    if (const Node* n = r.optional("lod_pixel_error"))
        if (auto v = readLodPixelError(*n, d)) p.lodPixelError = *v;
    if (const Node* n = r.optional("depth_prepass")) {
        if (n->isScalar() && n->text() == "auto") {
            p.depthPrepassAuto = true;
        } else if (auto b = readBool(*n, d)) {
            p.depthPrepass = *b;
            p.depthPrepassAuto = false;
        }
    }
    if (const Node* n = r.optional("jitter_if"))
        if (auto s = readString(*n, d)) {
            p.jitterIf = *s;
            p.jitterPos = n->pos();
        }
    if (const Node* n = r.optional("switches")) {
        if (!n->isMap()) d.error(n->pos(), "switches must map names to true or false");
        for (std::size_t i = 0; n->isMap() && i < n->size(); ++i)
            if (auto b = readBool(n->items()[i], d)) p.switches.emplace_back(n->keys()[i].text(), *b);
    }
    if (const Node* n = r.optional("quality")) {
        if (!n->isMap()) d.error(n->pos(), "quality must map preset names (low, ...) to what each changes");
        for (std::size_t i = 0; n->isMap() && i < n->size(); ++i) {
            QualityPreset q{n->keys()[i].text(), n->keys()[i].pos(), {}, {}, {}, {}, {}};
            if (q.name == "high") d.error(q.pos, "'high' is the pipeline as the file says; name the other presets (low, ...)");
            MapReader qr(n->items()[i], d, "quality preset", {"switches", "effects", "samples", "lod_pixel_error"});
            if (!qr.valid()) continue;
            if (const Node* sw = qr.optional("switches")) {
                if (!sw->isMap()) d.error(sw->pos(), "switches must map names to true or false");
                for (std::size_t k = 0; sw->isMap() && k < sw->size(); ++k)
                    if (auto b = readBool(sw->items()[k], d)) q.switches.emplace_back(sw->keys()[k].text(), *b);
            }
            if (const Node* fx = qr.optional("effects")) {
                if (!fx->isMap()) d.error(fx->pos(), "effects must map effect files to parameter values");
                for (std::size_t k = 0; fx->isMap() && k < fx->size(); ++k) {
                    const Node& values = fx->items()[k];
                    if (!values.isMap()) {
                        d.error(values.pos(), "the values of " + fx->keys()[k].text() + " must be a mapping of parameter to value");
                        continue;
                    }
                    q.effects.emplace_back(fx->keys()[k].text(), readNumberValues(values, d));
                    q.effectPos.push_back(fx->keys()[k].pos());
                }
            }
            if (const Node* sa = qr.optional("samples")) {
                if (!sa->isMap()) d.error(sa->pos(), "samples must map target names to 1, 2, 4 or 8");
                for (std::size_t k = 0; sa->isMap() && k < sa->size(); ++k)
                    if (auto v = readFloats(sa->items()[k], 1, d)) {
                        const float count = (*v)[0];
                        if (count != 1.0f && count != 2.0f && count != 4.0f && count != 8.0f)
                            d.error(sa->items()[k].pos(), "samples must be 1, 2, 4 or 8");
                        else q.samples.emplace_back(sa->keys()[k].text(), static_cast<int>(count));
                    }
            }
            if (const Node* lod = qr.optional("lod_pixel_error")) q.lodPixelError = readLodPixelError(*lod, d);
            qr.finish();
            p.quality.push_back(std::move(q));
        }
    }
    if (const Node* n = r.optional("targets")) {
        if (!n->isMap()) d.error(n->pos(), "targets must be a mapping of name to target");
        for (std::size_t i = 0; n->isMap() && i < n->size(); ++i) p.targets.push_back(readTarget(n->keys()[i], n->items()[i], d));
    }
    if (const Node* n = r.required("passes")) {
        if (!n->isSequence()) d.error(n->pos(), "passes must be a list");
        for (std::size_t i = 0; n->isSequence() && i < n->size(); ++i) p.passes.push_back(readPass(n->items()[i], d));
    }
    if (const Node* n = r.required("output"))
        if (auto s = readString(*n, d)) {
            p.output = *s;
            p.outputPos = n->pos();
        }
    r.finish();
    // References: every target a pass names exists.
    auto known = [&](const std::string& name) {
        const std::string base = name.substr(0, name.find('.'));
        return p.target(base) != nullptr;
    };
    for (const PassDesc& pass : p.passes) {
        if (!pass.from.empty() && !known(pass.from)) d.error(pass.pos, "pass copies from unknown target '" + pass.from + "'");
        if (!pass.target.empty() && !known(pass.target)) d.error(pass.pos, "pass names unknown target '" + pass.target + "'");
        for (const auto& [param, target] : pass.inputs)
            if (!known(target)) d.error(pass.pos, "input '" + param + "' names unknown target '" + target + "'");
        for (const auto& [key, name] : {std::pair{"enabled_if", pass.enabledIf}, std::pair{"gbuffer_if", pass.gbufferIf}}) {
            if (name.empty()) continue;
            bool declared = false;
            for (const auto& [n, on] : p.switches) declared = declared || n == name;
            if (!declared) d.error(pass.pos, std::string(key) + " names '" + name + "', which is not one of the pipeline's switches");
        }
        const TargetDesc* drawn = p.target(pass.target);
        // The G-buffer every `gbuffer` variant writes (shaders/include/tessera/gbuffer.glsl) is three half-float
        // targets; fewer, repeated or 8-bit ones were accepted and drew deferred PBR black (hostile input #15).
        const bool scenePass = pass.type == PassType::Scene;  // elsewhere a gbuffer is an error of its own
        if (scenePass && !pass.gbuffer.empty() && pass.gbuffer.size() < 3)
            d.error(pass.pos, "a G-buffer is three targets (shaders/include/tessera/gbuffer.glsl: base colour + metallic, normal + roughness, "
                              "receiver normal + occlusion + flag); this one lists " + std::to_string(pass.gbuffer.size()));
        for (std::size_t i = 0; scenePass && i < pass.gbuffer.size(); ++i) {
            const std::string& name = pass.gbuffer[i];
            if (std::find(pass.gbuffer.begin(), pass.gbuffer.begin() + static_cast<std::ptrdiff_t>(i), name) != pass.gbuffer.begin() + static_cast<std::ptrdiff_t>(i))
                d.error(pass.pos, "gbuffer names '" + name + "' twice: each G-buffer target is an attachment of its own");
            if (name == pass.target) d.error(pass.pos, "gbuffer names the pass's own target '" + name + "': the G-buffer is drawn beside it");
        }
        for (const std::string& name : pass.gbuffer) {
            const TargetDesc* t = p.target(name);
            if (!t) d.error(pass.pos, "gbuffer names unknown target '" + name + "'");
            else if (t->format == TargetFormat::Rgba8 || t->format == TargetFormat::R32f)
                d.error(pass.pos, "G-buffer target '" + name + "' is " + (t->format == TargetFormat::Rgba8 ? "rgba8" : "r32f") +
                                      ": it holds signed normals and linear colour in four channels (rgba16f or rgba32f)");
            else if (t->format == TargetFormat::Depth) d.error(pass.pos, "G-buffer target '" + name + "' is depth only: it needs a colour format");
            else if (t->samples > 1) d.error(pass.pos, "G-buffer target '" + name + "' is multisampled: the lighting reads one sample per pixel (samples: 1)");
            else if (drawn && t->scale != drawn->scale) d.error(pass.pos, "G-buffer target '" + name + "' has another scale than '" + pass.target + "': they are drawn together");
        }
        if (pass.swap) {
            const TargetDesc* a = p.target(pass.from);
            const TargetDesc* b = p.target(pass.target);
            if (a && b && (a->format != b->format || a->scale != b->scale || a->samples != b->samples || a->depth || b->depth || a->mips != b->mips))
                d.error(pass.pos, "swap trades the images of '" + pass.from + "' and '" + pass.target +
                                      "': they need one format, scale, sample count and mip count, and no depth");
        }
        if (!pass.bypass.empty()) {
            bool input = false;
            for (const auto& [param, target] : pass.inputs) input = input || param == pass.bypass;
            if (!input) d.error(pass.pos, "bypass names '" + pass.bypass + "', which is not one of the pass's inputs");
        }
    }
    if (!p.jitterIf.empty()) {
        bool declared = false;
        for (const auto& [n, on] : p.switches) declared = declared || n == p.jitterIf;
        if (!declared) d.error(p.jitterPos, "jitter_if names '" + p.jitterIf + "', which is not one of the pipeline's switches");
    }
    for (const QualityPreset& q : p.quality)
        for (const auto& [name, on] : q.switches) {
            bool declared = false;
            for (const auto& [n, v] : p.switches) declared = declared || n == name;
            if (!declared) d.error(q.pos, "quality preset '" + q.name + "' sets switch '" + name + "', which is not one of the pipeline's switches");
        }
    for (const QualityPreset& q : p.quality)
        for (const auto& [name, count] : q.samples) {
            const TargetDesc* t = p.target(name);
            if (!t) d.error(q.pos, "quality preset '" + q.name + "' sets the samples of '" + name + "', which is not one of the pipeline's targets");
            else if (count > 1 && t->format == TargetFormat::Depth) d.error(q.pos, "quality preset '" + q.name + "': a depth-only target is not multisampled");
        }
    for (const PassDesc& pass : p.passes)
        if (pass.depthOnly)
            if (const TargetDesc* t = p.target(pass.target); t && !t->depth && t->format != TargetFormat::Depth)
                d.error(pass.pos, "a depth_only pass draws into a target with depth: '" + pass.target + "' has none (add depth: true)");
    if (!p.output.empty() && !known(p.output)) d.error(p.outputPos, "output names unknown target '" + p.output + "'");
    if (d.hasErrors()) return d;
    return p;
}

const QualityPreset* PipelineDesc::preset(const std::string& name) const {
    for (const QualityPreset& q : quality)
        if (q.name == name) return &q;
    return nullptr;
}

Result<PipelineDesc> loadPipeline(const std::string& path, const asset::AssetRoots& roots) {
    auto document = loadDocument(roots.resolve(path), path);
    if (!document) return std::move(document.diagnostics());
    auto pipeline = parsePipeline(*document);
    if (!pipeline) return pipeline;
    Diagnostics d;
    for (const PassDesc& pass : pipeline->passes)
        if (!pass.effect.empty()) checkNamedFile(roots, pass.effect, pass.pos, "post effect", d);
    // A quality preset's effect values, checked as a material's are (hostile input #16: a misspelt effect path was
    // ignored and tessMode 7 applied): the effect must exist, and each value be one of its parameters, in range.
    for (const QualityPreset& q : pipeline->quality)
        for (std::size_t i = 0; i < q.effects.size(); ++i) {
            const auto& [effectPath, values] = q.effects[i];
            const SourcePos& pos = i < q.effectPos.size() ? q.effectPos[i] : q.pos;
            if (!checkNamedFile(roots, effectPath, pos, "quality preset '" + q.name + "' effect", d)) continue;
            auto effect = loadEffect(effectPath, roots);
            if (!effect) {
                d.append(effect.diagnostics());
                continue;
            }
            validateMaterialValues(values, *effect, effectPath, d);
        }
    if (d.hasErrors()) return d;
    return pipeline;
}

}  // namespace tessera::describe
