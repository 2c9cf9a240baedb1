#include "tessera/describe/effect_desc.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>

namespace tessera::describe {

const char* stageKey(Stage stage) {
    return enumName(stage).data();  // the table's names are string literals
}

const char* passKey(PassKind pass) {
    return enumName(pass).data();
}

const char* paramTypeKey(ParamType type) {
    return enumName(type).data();
}

const char* engineBindingKey(EngineBinding binding) { return enumName(binding).data(); }

ParamType engineBindingType(EngineBinding binding) {
    switch (binding) {
        case EngineBinding::None:
        case EngineBinding::CameraFocusDistance:
        case EngineBinding::CameraFocusRange:
        case EngineBinding::CameraCocScale: return ParamType::Float;
        case EngineBinding::ModelBaseColorMap:
        case EngineBinding::ModelNormalMap:
        case EngineBinding::ModelOcclusionMap:
        case EngineBinding::ModelRoughnessMap: return ParamType::Texture2D;
        case EngineBinding::ModelHasBaseColorMap:
        case EngineBinding::ModelHasNormalMap:
        case EngineBinding::ModelHasOcclusionMap:
        case EngineBinding::ModelHasRoughnessMap: return ParamType::Bool;
    }
    return ParamType::Float;
}

std::size_t paramComponents(ParamType type) {
    switch (type) {
        case ParamType::Float:
        case ParamType::Int:
        case ParamType::Bool: return 1;
        case ParamType::Vec2: return 2;
        case ParamType::Vec3:
        case ParamType::Color: return 3;
        case ParamType::Vec4: return 4;
        case ParamType::Mat4: return 16;
        case ParamType::Texture2D:
        case ParamType::TextureCube: return 0;
    }
    return 0;
}

const ParameterDesc* EffectDesc::parameter(const std::string& name) const {
    for (const ParameterDesc& p : parameters)
        if (p.name == name) return &p;
    return nullptr;
}

std::string AxisDesc::defineValue(std::size_t index) const {
    return type == AxisType::Int ? values.at(index) : std::to_string(index);
}

const AxisDesc* EffectDesc::axis(const std::string& name) const {
    for (const AxisDesc& a : axes)
        if (a.name == name) return &a;
    return nullptr;
}

std::size_t axisPermutationCount(const EffectDesc& effect) {
    std::size_t count = 1;
    for (const AxisDesc& a : effect.axes) {
        const std::size_t n = std::max<std::size_t>(1, a.values.size());
        count = count > SIZE_MAX / n ? SIZE_MAX : count * n;
    }
    return count;
}

std::vector<std::vector<Define>> axisPermutations(const EffectDesc& effect, std::size_t limit) {
    // An odometer over the axes, starting at every default, so the first permutation is the one a material
    // that names no axis gets.
    std::vector<std::size_t> digit(effect.axes.size(), 0);
    std::vector<std::vector<Define>> out;
    while (out.size() < limit) {
        std::vector<Define> defines;
        for (std::size_t a = 0; a < effect.axes.size(); ++a) {
            const AxisDesc& axis = effect.axes[a];
            const std::size_t index = (axis.defaultIndex + digit[a]) % std::max<std::size_t>(1, axis.values.size());
            defines.push_back({axis.name, axis.defineValue(index), axis.pos});
        }
        out.push_back(std::move(defines));
        std::size_t a = 0;
        for (; a < digit.size(); ++a) {
            if (++digit[a] < effect.axes[a].values.size()) break;
            digit[a] = 0;
        }
        if (a == digit.size()) break;
    }
    return out;
}

std::vector<Define> axisConstants(const EffectDesc& effect) {
    std::vector<Define> out;
    for (const AxisDesc& a : effect.axes) {
        if (a.type != AxisType::Enum) continue;
        for (std::size_t i = 0; i < a.values.size(); ++i) {
            std::string suffix;
            for (char c : a.values[i]) suffix += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
            out.push_back({a.name + "_" + suffix, std::to_string(i), a.pos});
        }
    }
    return out;
}

std::vector<PassKind> variantsOf(const EffectDesc& effect) {
    if (effect.kind == EffectKind::Post || effect.hasStage(Stage::Compute)) {
        std::vector<PassKind> forms;
        if (effect.hasStage(Stage::Fragment)) forms.push_back(PassKind::Forward);
        if (effect.hasStage(Stage::Compute)) forms.push_back(PassKind::Compute);
        return forms;
    }
    std::vector<PassKind> out{PassKind::Forward};
    for (PassKind pass : {PassKind::Shadow, PassKind::ShadowCube, PassKind::ShadowCubeInstanced, PassKind::ShadowCubeFace}) {
        const auto& override = effect.passes[static_cast<std::size_t>(pass)];
        const auto& shadow = effect.passes[static_cast<std::size_t>(PassKind::Shadow)];
        // `shadow: false` turns off every shadow variant: the object casts no shadow at all.
        if ((override && override->disabled) || (shadow && shadow->disabled)) continue;
        out.push_back(pass);
    }
    // Every scene effect can say how its objects moved (the engine's fragment stage); `motion: false` turns it off. A
    // geometry stage of the effect's own would have to hand on the motion (shadow_pass.glsl): without a `motion:`
    // override naming its stages such an effect has none, and its objects move as the camera says.
    if (const auto& motion = effect.passes[static_cast<std::size_t>(PassKind::Motion)]; motion ? !motion->disabled : !effect.hasStage(Stage::Geometry))
        out.push_back(PassKind::Motion);
    // Opt-in: an effect whose fragment stage can write its surface instead of lighting it says so.
    if (const auto& gbuffer = effect.passes[static_cast<std::size_t>(PassKind::GBuffer)]; gbuffer && !gbuffer->disabled)
        out.push_back(PassKind::GBuffer);
    return out;
}

namespace {
constexpr const char* kShadowFragment = "shaders/engine/shadow_depth.frag";
constexpr const char* kCubeFragment = "shaders/engine/shadow_cube.frag";
constexpr const char* kCubeGeometry = "shaders/engine/shadow_cube.geom";
constexpr const char* kMotionFragment = "shaders/engine/motion.frag";

const char* passDefine(PassKind pass) {
    switch (pass) {
        case PassKind::Forward: return "TESSERA_PASS_FORWARD";
        case PassKind::Shadow: return "TESSERA_PASS_SHADOW";
        case PassKind::ShadowCube: return "TESSERA_PASS_SHADOW_CUBE_LAYERED";
        case PassKind::ShadowCubeInstanced: return "TESSERA_PASS_SHADOW_CUBE_INSTANCED";
        case PassKind::ShadowCubeFace: return "TESSERA_PASS_SHADOW_CUBE_FACE";
        case PassKind::Compute: return "TESSERA_PASS_COMPUTE";
        case PassKind::GBuffer: return "TESSERA_PASS_GBUFFER";
        case PassKind::Motion: return "TESSERA_PASS_MOTION";
    }
    return "TESSERA_PASS_FORWARD";
}
void makeDepthOnly(RenderState& state) {
    state.blend = BlendMode::Off;
    state.colorWrite = false;
    state.depthWrite = true;
    if (state.depthTest == DepthTest::Off) state.depthTest = DepthTest::Less;
}
}  // namespace

Result<VariantDesc> resolveVariant(const EffectDesc& effect, PassKind pass) {
    VariantDesc v;
    v.pass = pass;
    v.stages = effect.stages;
    v.defines = effect.defines;
    v.state = effect.state;
    v.patchVertices = effect.patchVertices;
    const std::vector<Define> constants = axisConstants(effect);
    v.defines.insert(v.defines.end(), constants.begin(), constants.end());
    v.defines.push_back({passDefine(pass), "1", {}});
    if (pass == PassKind::Compute || (pass == PassKind::Forward && effect.hasStage(Stage::Compute))) {
        // One descriptor, two forms: the compute form keeps only the compute stage, the fragment form drops it.
        const auto compute = v.stages[static_cast<std::size_t>(Stage::Compute)];
        if (pass == PassKind::Compute) {
            v.stages = {};
            v.stages[static_cast<std::size_t>(Stage::Compute)] = compute;
        } else {
            v.stages[static_cast<std::size_t>(Stage::Compute)].reset();
        }
    }
    const bool cube = pass == PassKind::ShadowCube || pass == PassKind::ShadowCubeInstanced || pass == PassKind::ShadowCubeFace;
    if (cube) v.defines.push_back({"TESSERA_PASS_SHADOW_CUBE", "1", {}});
    if (isDepthPass(pass)) {
        v.defines.push_back({"TESSERA_PASS_SHADOW_ANY", "1", {}});
        // Depth only: the forward fragment stage is replaced, the geometry stages are kept as they are so
        // that tessellated, displaced geometry casts exactly the shadow of what the camera sees.
        v.stages[static_cast<std::size_t>(Stage::Fragment)] = StageRef{cube ? kCubeFragment : kShadowFragment, {}};
        makeDepthOnly(v.state);
    }
    if (pass == PassKind::Motion) {
        // The geometry stages as they are, the engine's fragment stage: screen motion into colour, depth as drawn.
        v.stages[static_cast<std::size_t>(Stage::Fragment)] = StageRef{kMotionFragment, {}};
        v.state.blend = BlendMode::Off;
        v.state.colorWrite = true;
        v.state.depthWrite = true;
        if (v.state.depthTest == DepthTest::Off) v.state.depthTest = DepthTest::Less;
    }
    if (pass == PassKind::ShadowCube) {
        auto& geometry = v.stages[static_cast<std::size_t>(Stage::Geometry)];
        const auto& override = effect.passes[static_cast<std::size_t>(pass)];
        const bool overridesGeometry = override && override->stages[static_cast<std::size_t>(Stage::Geometry)];
        if (geometry && !overridesGeometry) {
            Diagnostics d;
            d.error(geometry->pos,
                    "the layered cube shadow pass needs the engine's geometry stage, but this effect has its own; override "
                    "passes.shadow_cube.stages.geometry or disable it with 'shadow_cube: false'");
            return d;
        }
        geometry = StageRef{kCubeGeometry, {}};
    }
    if (pass == PassKind::ShadowCubeInstanced) v.needsViewportLayer = true;
    if (const auto& override = effect.passes[static_cast<std::size_t>(pass)]) {
        for (std::size_t s = 0; s < kStageCount; ++s)
            if (override->stages[s]) v.stages[s] = override->stages[s];
        for (const Define& d : override->defines) v.defines.push_back(d);
        // An override's state is resolved over the forward state (applyEffectDefaults), so fields it does not name would
        // bring back blending or a disabled depth write: a shadow pass stays depth only whatever it changes.
        if (override->state) {
            v.state = *override->state;
            if (isDepthPass(pass)) makeDepthOnly(v.state);
        }
    }
    // Geometry past the far plane is drawn: tessellated effects must not cull their patches by it.
    if (v.state.depthClamp) v.defines.push_back({"TESSERA_DEPTH_CLAMP", "1", {}});
    // Its alpha is the share of samples covered (also defined by a material whose `state:` turns it on).
    if (v.state.alphaToCoverage && pass == PassKind::Forward) v.defines.push_back({"TESSERA_ALPHA_TO_COVERAGE", "1", {}});
    return v;
}

std::optional<std::size_t> firstOutOfRange(const ParameterDesc& p, const std::vector<float>& values) {
    if (!p.hasRange) return std::nullopt;
    const std::size_t components = std::max<std::size_t>(1, paramComponents(p.type));
    for (std::size_t element = 0; element * components < values.size(); ++element) {
        const std::size_t first = element * components;
        const std::size_t end = std::min(values.size(), first + components);
        if (p.arraySize > 0 && std::all_of(values.begin() + static_cast<std::ptrdiff_t>(first), values.begin() + static_cast<std::ptrdiff_t>(end),
                                           [](float v) { return v == 0.0f; }))
            continue;
        for (std::size_t i = first; i < end; ++i) {
            const auto [lo, hi] = p.rangeOf(i);
            if (!(values[i] >= lo && values[i] <= hi)) return i;
        }
    }
    return std::nullopt;
}

std::string rangePlace(const ParameterDesc& p, std::size_t i) {
    const std::size_t components = std::max<std::size_t>(1, paramComponents(p.type));
    std::string where;
    if (p.arraySize > 0) where += "element " + std::to_string(i / components);
    if (!p.componentRanges.empty()) where += (where.empty() ? "" : ", ") + std::string("component ") + std::to_string(i % components);
    return where.empty() ? where : " (" + where + ")";
}

}  // namespace tessera::describe
