#include "tessera/describe/effect_parser.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "tessera/core/text.hpp"
#include "tessera/describe/document_resolve.hpp"
#include "tessera/describe/schema_reader.hpp"
#include "effect_sections.hpp"

namespace tessera::describe {

namespace {

const std::vector<std::string>& kStageKeys = enumNameList<Stage>();
const std::vector<std::string>& kPassKeys = enumNameList<PassKind>();
const std::vector<std::string> kBuiltinTextures = {"white", "black", "flat_normal"};

StageSet readStages(const Node& node, Diagnostics& d) {
    StageSet out;
    MapReader reader(node, d, "stages", kStageKeys);
    for (std::size_t s = 0; s < kStageCount; ++s) {
        if (const Node* stage = reader.optional(kStageKeys[s]))
            if (auto path = readString(*stage, d)) out[s] = StageRef{*path, stage->pos()};
    }
    return out;
}

std::vector<Define> readDefines(const Node& node, Diagnostics& d) {
    std::vector<Define> out;
    if (!node.isMap()) {
        d.error(node.pos(), "defines must be a mapping of NAME: value");
        return out;
    }
    for (std::size_t i = 0; i < node.size(); ++i) {
        const Node& key = node.keys()[i];
        const Node& value = node.items()[i];
        const std::string& name = key.text();
        if (!detail::isIdentifier(name)) d.error(key.pos(), "define name '" + name + "' is not a GLSL identifier");
        if (startsWith(name, "TESSERA_")) d.error(key.pos(), "define names starting with TESSERA_ are reserved for the engine");
        if (!value.isScalar()) {
            d.error(value.pos(), "define values must be numbers, true/false or text, found " + std::string(Node::kindName(value.kind())));
            continue;
        }
        std::string text = value.text() == "true" ? "1" : value.text() == "false" ? "0" : value.text();
        out.push_back({name, text, key.pos()});
    }
    return out;
}

SamplerDesc readSampler(const Node& node, Diagnostics& d) {
    SamplerDesc s;
    MapReader reader(node, d, "sampler", {"filter", "wrap", "anisotropy"});
    if (const Node* n = reader.optional("filter"))
        if (auto e = readEnum<Filter>(*n, "filter", d)) s.filter = *e;
    if (const Node* n = reader.optional("wrap"))
        if (auto e = readEnum<Wrap>(*n, "wrap mode", d)) s.wrap = *e;
    if (const Node* n = reader.optional("anisotropy"))
        if (auto v = readNumber(*n, d)) {
            s.anisotropy = static_cast<float>(*v);
            s.anisotropyPos = n->pos();
        }
    return s;
}

std::optional<ParameterDesc> readParameter(const Node& key, const Node& node, Diagnostics& d) {
    ParameterDesc p;
    p.name = key.text();
    p.pos = key.pos();
    MapReader reader(node, d, "parameter '" + p.name + "'",
                     {"type", "array", "default", "range", "ui", "description", "define", "srgb", "sampler", "smoothing", "bind", "used_when", "ignored_when"});
    if (!reader.valid()) return std::nullopt;
    const Node* typeNode = reader.required("type");
    if (!typeNode) return std::nullopt;
    const auto type = readEnum<ParamType>(*typeNode, "parameter type", d);
    if (!type) return std::nullopt;
    p.type = *type;
    if (isTexture(p.type)) {
        if (const Node* n = reader.optional("default"))
            if (auto t = readString(*n, d)) p.texture = *t;
        if (const Node* n = reader.optional("srgb"))
            if (auto b = readBool(*n, d)) p.srgb = *b;
        if (const Node* n = reader.optional("sampler")) p.sampler = readSampler(*n, d);
        if (const Node* n = reader.optional("smoothing")) {
            MapReader smoothing(*n, d, "smoothing of '" + p.name + "'", {"enabled", "radius"});
            if (const Node* e = smoothing.required("enabled"))
                if (auto s = readString(*e, d)) p.smoothEnabled = *s;
            if (const Node* r = smoothing.required("radius"))
                if (auto s = readString(*r, d)) p.smoothRadius = *s;
        }
    } else {
        if (const Node* n = reader.optional("array"))
            if (auto v = readInt(*n, d)) {
                if (*v < 1 || *v > 64) d.error(n->pos(), "array size must be between 1 and 64");
                else p.arraySize = *v;
            }
        if (const Node* n = reader.optional("default")) {
            if (auto v = readParameterValue(*n, p.type, d, p.arraySize)) p.defaultValue = *v;
            p.defaultPos = n->pos();
        }
        if (const Node* n = reader.optional("range")) {
            p.rangePos = n->pos();
            if (n->isSequence() && n->size() > 0 && n->items()[0].isSequence()) {
                // One [lo, hi] per component.
                const std::size_t components = paramComponents(p.type);
                if (n->size() != components) {
                    d.error(n->pos(), "a range per component needs " + std::to_string(components) + " [low, high] pairs for a " +
                                          std::string(paramTypeKey(p.type)) + ", found " + std::to_string(n->size()));
                } else {
                    bool ok = true;
                    for (std::size_t c = 0; c < n->size(); ++c)
                        if (auto r = readFloats(n->items()[c], 2, d)) p.componentRanges.emplace_back((*r)[0], (*r)[1]);
                        else ok = false;
                    if (ok) {
                        p.hasRange = true;
                        p.rangeMin = p.componentRanges[0].first;
                        p.rangeMax = p.componentRanges[0].second;
                        for (const auto& [lo, hi] : p.componentRanges) {
                            p.rangeMin = std::min(p.rangeMin, lo);
                            p.rangeMax = std::max(p.rangeMax, hi);
                        }
                    } else {
                        p.componentRanges.clear();
                    }
                }
            } else if (auto r = readFloats(*n, 2, d)) {
                p.hasRange = true;
                p.rangeMin = (*r)[0];
                p.rangeMax = (*r)[1];
            }
        }
        if (const Node* n = reader.optional("define")) {
            if (auto t = readString(*n, d)) p.define = *t;
            p.definePos = n->pos();
        }
    }
    if (const Node* n = reader.optional("ui"))
        if (auto e = readEnum<UiHint>(*n, "ui hint", d)) p.ui = *e;
    if (const Node* n = reader.optional("bind"))
        if (auto e = readEnum<EngineBinding>(*n, "engine binding", d)) {
            p.bind = *e;
            p.bindPos = n->pos();
        }
    if (const Node* n = reader.optional("used_when"))
        if (auto t = readString(*n, d)) {
            p.usedWhen = *t;
            p.usedWhenPos = n->pos();
        }
    if (const Node* n = reader.optional("ignored_when"))
        if (auto t = readString(*n, d)) {
            p.ignoredWhen = *t;
            p.ignoredWhenPos = n->pos();
        }
    if (const Node* n = reader.optional("description"))
        if (auto t = readString(*n, d)) p.description = *t;
    return p;
}

void readPasses(const Node& node, EffectDesc& e, Diagnostics& d) {
    MapReader passes(node, d, "passes", kPassKeys);
    for (std::size_t k = 0; k < kPassKindCount; ++k) {
        const Node* passNode = passes.optional(kPassKeys[k]);
        if (!passNode) continue;
        PassOverride o;
        o.pos = passNode->pos();
        if (passNode->isScalar()) {
            if (auto b = readBool(*passNode, d)) o.disabled = !*b;
        } else {
            MapReader pass(*passNode, d, "pass '" + kPassKeys[k] + "'", {"stages", "defines", "state"});
            if (const Node* s = pass.optional("stages")) o.stages = readStages(*s, d);
            if (const Node* s = pass.optional("defines")) o.defines = readDefines(*s, d);
            if (const Node* s = pass.optional("state")) o.stateWritten = readRenderState(*s, d);
        }
        e.passes[k] = std::move(o);
    }
}

// `abstract`, `axes`, `variant_budget` and `tests` (issue #9).
void readSections(MapReader& reader, EffectDesc& e, Diagnostics& d) {
    if (const Node* n = reader.optional("extends"))
        d.error(n->pos(), "'extends' is resolved when the file is loaded (loadEffect), not by parseEffect");
    if (const Node* n = reader.optional("abstract"))
        if (auto b = readBool(*n, d)) e.abstract = *b;
    if (const Node* n = reader.optional("axes")) e.axes = detail::readAxes(*n, d);
    if (const Node* n = reader.optional("variant_budget"))
        if (auto v = readInt(*n, d)) {
            e.variantBudget = *v;
            e.variantBudgetPos = n->pos();
        }
    if (const Node* n = reader.optional("tests")) e.tests = detail::readTests(*n, d);
}

}  // namespace

std::optional<std::vector<float>> readParameterValue(const Node& node, ParamType type, Diagnostics& d, int arraySize) {
    if (arraySize > 0) {
        if (!node.isSequence() || node.size() > static_cast<std::size_t>(arraySize)) {
            d.error(node.pos(), "expected a list of at most " + std::to_string(arraySize) + " " + paramTypeKey(type) + " values" +
                                    (node.isSequence() ? ", found " + std::to_string(node.size()) : std::string()));
            return std::nullopt;
        }
        std::vector<float> out;
        bool ok = true;
        for (const Node& item : node.items()) {
            auto v = readParameterValue(item, type, d, 0);
            ok = ok && v.has_value();
            if (v) out.insert(out.end(), v->begin(), v->end());
        }
        if (!ok) return std::nullopt;
        out.resize(paramComponents(type) * static_cast<std::size_t>(arraySize), 0.0f);
        return out;
    }
    switch (type) {
        case ParamType::Bool: {
            const auto b = readBool(node, d);
            if (!b) return std::nullopt;
            return std::vector<float>{*b ? 1.0f : 0.0f};
        }
        case ParamType::Int: {
            const auto i = readInt(node, d);
            if (!i) return std::nullopt;
            return std::vector<float>{static_cast<float>(*i)};
        }
        case ParamType::Texture2D:
        case ParamType::TextureCube: d.error(node.pos(), "textures take a file path"); return std::nullopt;
        default: return readFloats(node, paramComponents(type), d);
    }
}

std::optional<RenderStateOverride> readRenderState(const Node& node, Diagnostics& d) {
    RenderStateOverride s;
    const std::size_t before = d.size();
    MapReader reader(node, d, "state", {"cull", "depth_test", "depth_write", "blend", "polygon_offset", "wireframe", "depth_clamp", "alpha_to_coverage"});
    if (const Node* n = reader.optional("cull")) s.cull = readEnum<CullMode>(*n, "cull mode", d);
    if (const Node* n = reader.optional("depth_test")) s.depthTest = readEnum<DepthTest>(*n, "depth test", d);
    if (const Node* n = reader.optional("depth_write")) s.depthWrite = readBool(*n, d);
    if (const Node* n = reader.optional("blend")) s.blend = readEnum<BlendMode>(*n, "blend mode", d);
    if (const Node* n = reader.optional("polygon_offset"))
        if (auto v = readFloats(*n, 2, d)) s.polygonOffset = std::array<float, 2>{(*v)[0], (*v)[1]};
    if (const Node* n = reader.optional("wireframe")) s.wireframe = readBool(*n, d);
    if (const Node* n = reader.optional("depth_clamp")) s.depthClamp = readBool(*n, d);
    if (const Node* n = reader.optional("alpha_to_coverage")) s.alphaToCoverage = readBool(*n, d);
    reader.finish();
    if (d.size() != before) return std::nullopt;
    return s;
}

Result<EffectDesc> parseEffect(const Node& root) {
    Diagnostics d;
    EffectDesc e;
    e.path = root.pos().file;
    e.pos = root.pos();
    MapReader reader(root, d, "effect", {"schema", "extends", "abstract", "kind", "animated", "description", "stages", "patch_vertices",
                                         "defines", "state", "parameters", "passes", "axes", "variant_budget", "tests"});
    if (!reader.valid()) return d;
    readSchemaVersion(reader.optional("schema"), root, "effect", kEffectSchemaVersion, d);
    readSections(reader, e, d);
    if (const Node* n = reader.optional("kind"))
        if (auto k = readEnum<EffectKind>(*n, "effect kind", d)) e.kind = *k;
    (void)reader.optional("description");
    if (const Node* n = reader.optional("animated"))
        if (auto b = readBool(*n, d)) e.animated = *b;
    // An abstract base may leave the stages to its children.
    if (const Node* n = e.abstract ? reader.optional("stages") : reader.required("stages")) e.stages = readStages(*n, d);
    if (const Node* n = reader.optional("patch_vertices"))
        if (auto v = readInt(*n, d)) {
            e.patchVertices = *v;
            e.patchVerticesPos = n->pos();
        }
    if (const Node* n = reader.optional("defines")) e.defines = readDefines(*n, d);
    if (const Node* n = reader.optional("state"))
        if (auto s = readRenderState(*n, d)) e.stateWritten = *s;
    if (const Node* n = reader.optional("parameters")) {
        if (!n->isMap()) d.error(n->pos(), "parameters must be a mapping of name to description");
        for (std::size_t i = 0; n->isMap() && i < n->size(); ++i)
            if (auto p = readParameter(n->keys()[i], n->items()[i], d)) e.parameters.push_back(std::move(*p));
    }
    if (const Node* n = reader.optional("passes")) readPasses(*n, e, d);
    reader.finish();
    if (d.hasErrors()) return d;
    return Result<EffectDesc>(std::move(e), std::move(d));
}

void applyEffectDefaults(EffectDesc& e) {
    e.state = e.stateWritten.over(RenderState{});
    // A pass's state is written over the effect's, so naming one field keeps the others.
    for (auto& pass : e.passes)
        if (pass && pass->stateWritten) pass->state = pass->stateWritten->over(e.state);
    // Tessellated effects read quads unless told otherwise.
    if (e.tessellated() && e.patchVertices == 0) e.patchVertices = 4;
    for (ParameterDesc& p : e.parameters) {
        if (isTexture(p.type)) {
            if (p.texture.empty()) p.texture = "white";
            if (p.type == ParamType::TextureCube) p.sampler.wrap = Wrap::Clamp;  // cube faces never repeat
            continue;
        }
        if (!p.defaultValue.empty()) continue;
        p.defaultValue.assign(paramComponents(p.type) * static_cast<std::size_t>(std::max(1, p.arraySize)), 0.0f);
        if (p.type == ParamType::Mat4)
            for (int i = 0; i < 4; ++i) p.defaultValue[static_cast<std::size_t>(i * 5)] = 1.0f;
    }
}

namespace {

void validateStages(const EffectDesc& e, Diagnostics& d) {
    auto stageAt = [&](Stage s) { return e.stages[static_cast<std::size_t>(s)]; };
    const bool compute = e.hasStage(Stage::Compute);
    const bool bothForms = compute && e.kind == EffectKind::Post && e.hasStage(Stage::Fragment);
    if (bothForms) {
        // A post effect with a fragment and a compute form of the same stage.
        if (!e.hasStage(Stage::Vertex)) d.error(e.pos, "the fragment form of a post effect needs a vertex stage (shaders/engine/fullscreen.vert)");
        for (Stage s : {Stage::TessControl, Stage::TessEvaluation, Stage::Geometry})
            if (auto ref = stageAt(s)) d.error(ref->pos, std::string("a post effect cannot have a ") + stageKey(s) + " stage");
    } else if (compute) {
        for (Stage s : {Stage::Vertex, Stage::TessControl, Stage::TessEvaluation, Stage::Geometry, Stage::Fragment})
            if (auto ref = stageAt(s)) d.error(ref->pos, std::string("a compute effect cannot also have a ") + stageKey(s) + " stage");
    } else if (!e.abstract) {  // a base is complete only through its children
        if (!e.hasStage(Stage::Vertex)) d.error(e.pos, "effect has no vertex stage (stages.vertex)");
        if (!e.hasStage(Stage::Fragment)) d.error(e.pos, "effect has no fragment stage (stages.fragment)");
        if (e.hasStage(Stage::TessControl) != e.hasStage(Stage::TessEvaluation))
            d.error(e.pos, "tess_control and tess_evaluation stages must be given together");
    }
    if (const auto& forward = e.passes[static_cast<std::size_t>(PassKind::Forward)]; forward && forward->disabled)
        d.error(forward->pos, "the forward pass cannot be disabled");
}

// The default and the range may come from different files (a child overriding one of them): the error sits
// at the default and says where the parameter was inherited from.
void checkDefaultInRange(const ParameterDesc& p, Diagnostics& d) {
    SourcePos at = p.defaultPos.known() ? p.defaultPos : p.pos;
    if (at.inheritedFrom.empty()) at.inheritedFrom = p.pos.inheritedFrom;
    if (const auto i = firstOutOfRange(p, p.defaultValue)) {
        const auto [lo, hi] = p.rangeOf(*i);
        d.error(at, "default value " + std::to_string(p.defaultValue[*i]) + " of '" + p.name + "'" + rangePlace(p, *i) + " is outside its range [" +
                        std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
}

void validateParameter(const EffectDesc& e, const ParameterDesc& p, Diagnostics& d) {
    auto refers = [&](const std::string& name, ParamType type, const char* what) {
        if (name.empty()) return;
        const ParameterDesc* other = e.parameter(name);
        if (!other || other->type != type)
            d.error(p.pos, "smoothing of '" + p.name + "' names '" + name + "', which is not a " + what + " parameter of this effect");
    };
    refers(p.smoothEnabled, ParamType::Bool, "bool");
    refers(p.smoothRadius, ParamType::Int, "int");
    if (!p.usedWhen.empty()) {
        const ParameterDesc* gate = e.parameter(p.usedWhen);
        const AxisDesc* axis = e.axis(p.usedWhen);
        if (!(gate && gate->type == ParamType::Bool && !gate->define.empty()) && !(axis && axis->type == AxisType::Bool))
            d.error(p.usedWhenPos, "used_when of '" + p.name + "' names '" + p.usedWhen + "', which is neither a bool parameter with a define nor a bool axis");
    }
    if (!p.ignoredWhen.empty()) {
        const ParameterDesc* gate = e.parameter(p.ignoredWhen);
        if (!gate || gate->type != ParamType::Bool || gate == &p)
            d.error(p.ignoredWhenPos, "ignored_when of '" + p.name + "' names '" + p.ignoredWhen + "', which is not another bool parameter of this effect");
    }
    if (p.sampler.anisotropyPos.known() && (p.sampler.anisotropy < 1.0f || p.sampler.anisotropy > 16.0f))
        d.error(p.sampler.anisotropyPos, "anisotropy must be between 1 and 16");
    const bool inverted = (p.hasRange && p.rangeMin > p.rangeMax) ||
                          std::any_of(p.componentRanges.begin(), p.componentRanges.end(), [](const auto& r) { return r.first > r.second; });
    if (inverted) d.error(p.rangePos, "range minimum is larger than its maximum");
    else if (p.hasRange) checkDefaultInRange(p, d);
    if (!p.define.empty() && p.type != ParamType::Bool && p.type != ParamType::Int)
        d.error(p.definePos, "only bool and int parameters can map to a define");
    if (p.bind != EngineBinding::None && engineBindingType(p.bind) != p.type)
        d.error(p.bindPos, std::string("'") + engineBindingKey(p.bind) + "' fills a " + paramTypeKey(engineBindingType(p.bind)) +
                               " parameter, not a " + paramTypeKey(p.type) + " one");
}

void validateTests(const EffectDesc& e, Diagnostics& d) {
    for (const DescriptorTest& t : e.tests) {
        if (t.sizePos.known() && (t.width < 8 || t.height < 8 || t.width > 512 || t.height > 512))
            d.error(t.sizePos, "test size must be between 8 and 512");
        if (t.tolerancePos.known() && (t.tolerance < 0 || t.tolerance > 255)) d.error(t.tolerancePos, "tolerance must be between 0 and 255");
        if (t.minMatchingPos.known() && (t.minMatching <= 0.0 || t.minMatching > 1.0))
            d.error(t.minMatchingPos, "min_matching must be in (0, 1]");
    }
}

}  // namespace

void validateEffect(const EffectDesc& e, const Capabilities& caps, Diagnostics& d) {
    validateStages(e, d);
    if (e.patchVerticesPos.known() && (e.patchVertices < 1 || e.patchVertices > caps.maxPatchVertices))
        d.error(e.patchVerticesPos, "patch_vertices must be between 1 and " + std::to_string(caps.maxPatchVertices));
    if (e.variantBudgetPos.known() && (e.variantBudget < 1 || e.variantBudget > 4096))
        d.error(e.variantBudgetPos, "variant_budget must be between 1 and 4096");
    std::set<std::string> names;
    int textures = 0;
    for (const ParameterDesc& p : e.parameters) {
        if (!names.insert(p.name).second) d.error(p.pos, "parameter '" + p.name + "' is declared twice");
        validateParameter(e, p, d);
        textures += isTexture(p.type) ? 1 : 0;
    }
    // Declarations take units; what one stage of one variant samples (at most maxTextureUnits) is the linker's to check,
    // since a texture behind a switch is not in the variants without it.
    if (textures + kEngineTextureUnits > caps.maxCombinedTextureUnits)
        d.error(e.pos, "the effect declares " + std::to_string(textures) + " textures; with the engine's " + std::to_string(kEngineTextureUnits) +
                           " a draw binds at most " + std::to_string(caps.maxCombinedTextureUnits));
    validateTests(e, d);
    detail::checkSections(e, d);
    if (e.abstract || d.hasErrors()) return;
    // Every pass variant resolves now, not when it is first drawn: a layered cube pass over an effect's own
    // geometry stage is reported at load with the file's position.
    for (PassKind pass : variantsOf(e)) {
        if (pass == PassKind::ShadowCubeInstanced && !caps.viewportLayerArray) continue;  // never built on this device
        auto variant = resolveVariant(e, pass);
        if (!variant) d.append(variant.diagnostics());
    }
}

void checkEffectFiles(const EffectDesc& e, const asset::AssetRoots& roots, Diagnostics& d) {
    auto checkFile = [&](const std::optional<StageRef>& ref) {
        if (ref) checkNamedFile(roots, ref->path, ref->pos, "shader file", d);
    };
    for (const auto& ref : e.stages) checkFile(ref);
    for (const auto& pass : e.passes)
        if (pass)
            for (const auto& ref : pass->stages) checkFile(ref);
    for (const ParameterDesc& p : e.parameters) {
        if (!isTexture(p.type)) continue;
        bool builtin = false;
        for (const std::string& b : kBuiltinTextures) builtin = builtin || b == p.texture;
        if (builtin) continue;
        if (!roots.contains(p.texture)) d.error(p.pos, "default texture of '" + p.name + "' " + roots.outside(p.texture));
        else if (!pathExists(roots.resolve(p.texture)))
            d.error(p.pos, "default texture '" + p.texture + "' of '" + p.name + "' does not exist (builtins: " + joinList(kBuiltinTextures) + ")");
    }
}

Result<EffectDesc> readEffect(const Node& root, const Capabilities& capabilities) {
    auto effect = parseEffect(root);
    if (!effect) return effect;
    Diagnostics d = effect.diagnostics();
    EffectDesc e = effect.take();
    applyEffectDefaults(e);
    validateEffect(e, capabilities, d);
    if (d.hasErrors()) return d;
    return Result<EffectDesc>(std::move(e), std::move(d));
}

Result<EffectDesc> loadEffect(const std::string& path, const asset::AssetRoots& roots, const Capabilities& capabilities) {
    auto document = loadResolvedDocument(roots.resolve(path), path, "effect", roots);
    if (!document) return std::move(document.diagnostics());
    Diagnostics d = document.diagnostics();
    auto effect = readEffect(document->root, capabilities);
    d.append(effect.diagnostics());
    if (!effect) return d;
    effect->files = document->files;
    checkEffectFiles(*effect, roots, d);
    if (d.hasErrors()) return d;
    return Result<EffectDesc>(effect.take(), std::move(d));
}

}  // namespace tessera::describe
