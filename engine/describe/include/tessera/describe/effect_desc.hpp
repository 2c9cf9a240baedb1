#pragma once
// The validated, defaults-resolved description of an effect: plain data, no GL objects.
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tessera/core/enum_names.hpp"
#include "tessera/core/result.hpp"
#include "tessera/describe/render_state.hpp"

namespace tessera::describe {

enum class Stage { Vertex, TessControl, TessEvaluation, Geometry, Fragment, Compute };
inline constexpr std::size_t kStageCount = 6;
[[nodiscard]] const char* stageKey(Stage stage);  // "vertex", "tess_control", ...

// Pass variants. The three cube methods route the same geometry to the 6 faces of a cube map:
// a layered geometry stage (ShadowCube), gl_Layer from the last vertex stage of an instanced draw
// (ShadowCubeInstanced), or one face per draw (ShadowCubeFace, the six-pass fallback).
// Post effects may have two forms of the same stage: fragment (Forward: fullscreen triangle) and Compute
// (dispatched over the output target), selected in the pipeline file.
// GBuffer: the surface written into a scene pass's G-buffer instead of lit (deferred shading, issue #17); only
// effects that declare it (`passes: {gbuffer: ...}`) have it: the others light themselves in their forward pass.
// Motion: the object's motion on screen since the last frame (temporal anti-aliasing), drawn only for objects that
// moved; built when first drawn (isBuiltOnDemand), not with the material.
enum class PassKind { Forward, Shadow, ShadowCube, ShadowCubeInstanced, ShadowCubeFace, Compute, GBuffer, Motion };
inline constexpr std::size_t kPassKindCount = 8;
[[nodiscard]] inline bool isBuiltOnDemand(PassKind pass) { return pass == PassKind::Motion; }
// The depth-only variants (shadow maps, depth pre-pass, picking).
[[nodiscard]] inline bool isDepthPass(PassKind pass) {
    return pass == PassKind::Shadow || pass == PassKind::ShadowCube || pass == PassKind::ShadowCubeInstanced || pass == PassKind::ShadowCubeFace;
}
[[nodiscard]] const char* passKey(PassKind pass);  // "forward", "shadow", "shadow_cube", ...

enum class ParamType { Float, Int, Bool, Vec2, Vec3, Vec4, Color, Mat4, Texture2D, TextureCube };
[[nodiscard]] const char* paramTypeKey(ParamType type);
[[nodiscard]] std::size_t paramComponents(ParamType type);  // floats a value holds; 0 for textures
[[nodiscard]] inline bool isTexture(ParamType t) { return t == ParamType::Texture2D || t == ParamType::TextureCube; }

enum class Filter { Nearest, Linear, Trilinear };
enum class Wrap { Repeat, Clamp, Mirror };

struct SamplerDesc {
    Filter filter = Filter::Trilinear;
    Wrap wrap = Wrap::Repeat;
    float anisotropy = 8.0f;
    SourcePos anisotropyPos;  // where it was written (validation)
    // Set where they differ from the above (glTF samplers: wrapT apart from wrapS, magFilter apart from minFilter).
    std::optional<Wrap> wrapV;
    std::optional<Filter> magnify;
};

enum class UiHint { Auto, Slider, Drag, Color, Checkbox, Hidden };

// Values the engine supplies to a parameter, declared in the descriptor (`bind:`) instead of matched by name
// in C++: the camera's focus for depth of field, a model file's texture maps and whether it has them.
enum class EngineBinding {
    None,
    CameraFocusDistance,
    CameraFocusRange,
    CameraCocScale,
    ModelBaseColorMap,
    ModelHasBaseColorMap,
    ModelNormalMap,
    ModelHasNormalMap,
    ModelOcclusionMap,
    ModelHasOcclusionMap,
    ModelRoughnessMap,
    ModelHasRoughnessMap,
};
[[nodiscard]] const char* engineBindingKey(EngineBinding binding);  // "camera.focus_distance", ...
// The parameter type a binding fills (float, texture2d or bool).
[[nodiscard]] ParamType engineBindingType(EngineBinding binding);

struct ParameterDesc {
    std::string name;
    SourcePos pos;
    ParamType type = ParamType::Float;
    int arraySize = 0;                // > 0: a GLSL array of that many elements (e.g. ocean waves)
    // paramComponents(type) * max(1, arraySize) floats; ints and bools stored as floats. Empty after parsing
    // when the file gives none; the defaults fill it (zeros, identity for mat4).
    std::vector<float> defaultValue;
    bool hasRange = false;
    float rangeMin = 0.0f;  // with per-component ranges: the smallest minimum and largest maximum (UI bounds)
    float rangeMax = 1.0f;
    // `range: [[lo, hi], ...]`, one per component (a wave's direction, amplitude and wavelength); empty when one
    // range covers every component. Checked on every array element.
    std::vector<std::pair<float, float>> componentRanges;
    // The range of value component `i` (of a flattened value, array elements included).
    [[nodiscard]] std::pair<float, float> rangeOf(std::size_t i) const {
        return componentRanges.empty() ? std::pair(rangeMin, rangeMax) : componentRanges[i % componentRanges.size()];
    }
    UiHint ui = UiHint::Auto;
    std::string description;
    std::string define;       // non-empty: a compile-time switch (#define NAME value), not a uniform
    std::string texture;      // textures: default file or builtin ("white", "black", "flat_normal"); defaults: "white"
    bool srgb = false;
    SamplerDesc sampler;
    // Textures: a Gaussian-smoothed copy computed once when the image or these parameters change
    // (`smoothing: {enabled: BOOL_PARAM, radius: INT_PARAM}`), e.g. the terrain's heightmap smoothing.
    std::string smoothEnabled;
    std::string smoothRadius;
    EngineBinding bind = EngineBinding::None;
    // `used_when: SWITCH`: read only when that bool define parameter is on (e.g. a texture behind its
    // HAS_* switch), so a permutation without it is not told the parameter is unused.
    std::string usedWhen;
    SourcePos usedWhenPos;
    // `ignored_when: SWITCH`: the shader does not read this value while that bool parameter is on (a map
    // replaces it: the seed material's smoothness with useRoughnessMap). Inspectors say so.
    std::string ignoredWhen;
    SourcePos ignoredWhenPos;
    // Where the checked values were written, for validation's messages.
    SourcePos bindPos, defaultPos, rangePos, definePos;
};

// The index of the first value outside the parameter's range (per component where it has component ranges),
// or nullopt. In arrays an element of all zeros is an unused slot (what padding fills) and is not checked.
[[nodiscard]] std::optional<std::size_t> firstOutOfRange(const ParameterDesc& p, const std::vector<float>& values);
// " (element 2, component 3)" for messages about value index `i`; empty for a plain scalar range.
[[nodiscard]] std::string rangePlace(const ParameterDesc& p, std::size_t i);

struct Define {
    std::string name;
    std::string value;
    SourcePos pos;
};

struct StageRef {
    std::string path;  // relative to the asset root
    SourcePos pos;
};
using StageSet = std::array<std::optional<StageRef>, kStageCount>;

struct PassOverride {
    SourcePos pos;
    bool disabled = false;  // `shadow: false`
    StageSet stages;
    std::vector<Define> defines;
    std::optional<RenderStateOverride> stateWritten;  // as parsed
    std::optional<RenderState> state;                 // resolved over the effect's state by the defaults
};

enum class EffectKind { Surface, Post };

// A compile-time switch with a known set of values (`axes:`): every value is one permutation of every pass.
// The shader sees `#define NAME <index>`; enum axes also get `NAME_<VALUE>` constants (`#if QUALITY == QUALITY_HIGH`).
enum class AxisType { Bool, Enum, Int };
struct AxisDesc {
    std::string name;
    SourcePos pos;
    AxisType type = AxisType::Bool;
    std::vector<std::string> values;  // bool: false, true; enum: the names; int: the numbers of its range
    std::size_t defaultIndex = 0;
    [[nodiscard]] std::string defineValue(std::size_t index) const;  // what `#define NAME` gets
};

// A render the GL test suite makes of this effect (`tests:`), for every permutation of its axes within budget.
struct DescriptorTest {
    std::string name;
    SourcePos pos;
    std::string mesh;        // the scene file's mesh value, as JSON text
    std::string camera;      // the scene file's camera value, as JSON text; empty: a default camera
    std::string parameters;  // material parameter values, as JSON text
    std::vector<std::pair<std::string, SourcePos>> parameterKeys;  // for checking them against the declarations
    int width = 64;
    int height = 64;
    std::string expected;    // PNG path; empty: tests/golden/descriptors/<effect>.<test>[.<permutation>].png
    int tolerance = 3;
    double minMatching = 0.999;
    SourcePos sizePos, tolerancePos, minMatchingPos;
};

struct EffectDesc {
    std::string path;  // as shown in diagnostics
    SourcePos pos;
    EffectKind kind = EffectKind::Surface;
    bool animated = false;  // geometry moves with time: shadow maps holding it are re-rendered every frame
    StageSet stages;
    int patchVertices = 0;  // > 0 when tessellation stages are present (the defaults: 4)
    SourcePos patchVerticesPos;
    std::vector<Define> defines;
    RenderStateOverride stateWritten;  // as parsed
    RenderState state;                 // resolved by the defaults
    std::vector<ParameterDesc> parameters;
    std::array<std::optional<PassOverride>, kPassKindCount> passes;
    bool abstract = false;  // a base for `extends:` only: never compiled on its own
    std::vector<AxisDesc> axes;
    int variantBudget = 0;  // most distinct permutations compiled; 0: no budget
    SourcePos variantBudgetPos;
    std::vector<DescriptorTest> tests;
    std::vector<std::string> files;  // the descriptor and its `extends` bases, resolved (set by loadEffect)

    [[nodiscard]] const AxisDesc* axis(const std::string& name) const;
    [[nodiscard]] const ParameterDesc* parameter(const std::string& name) const;
    [[nodiscard]] bool hasStage(Stage s) const { return stages[static_cast<std::size_t>(s)].has_value(); }
    [[nodiscard]] bool tessellated() const { return hasStage(Stage::TessEvaluation); }
};

// What one pass variant compiles: resolved stages (engine stages filled in), defines and state.
struct VariantDesc {
    PassKind pass = PassKind::Forward;
    StageSet stages;
    std::vector<Define> defines;
    RenderState state;
    int patchVertices = 0;
    bool needsViewportLayer = false;  // ShadowCubeInstanced writes gl_Layer outside a geometry stage
};

// Every combination of the axes' values as defines (the first is all defaults), at most `limit` of them.
[[nodiscard]] std::vector<std::vector<Define>> axisPermutations(const EffectDesc& effect, std::size_t limit);
// How many permutations the axes make (saturating).
[[nodiscard]] std::size_t axisPermutationCount(const EffectDesc& effect);
// `NAME_VALUE` constants of enum axes, injected into every variant.
[[nodiscard]] std::vector<Define> axisConstants(const EffectDesc& effect);

// Pass variants an effect has: post effects only forward; surfaces forward + every shadow variant not disabled.
[[nodiscard]] std::vector<PassKind> variantsOf(const EffectDesc& effect);
// Derives a pass variant by rule from the forward stages unless the effect overrides it.
// Fails (with the override's position) when e.g. a layered cube pass would need a second geometry stage.
[[nodiscard]] Result<VariantDesc> resolveVariant(const EffectDesc& effect, PassKind pass);

}  // namespace tessera::describe

namespace tessera {
template <>
struct EnumNames<describe::Stage> {
    static constexpr std::array<std::string_view, 6> kNames{"vertex", "tess_control", "tess_evaluation", "geometry", "fragment", "compute"};
};
template <>
struct EnumNames<describe::PassKind> {
    static constexpr std::array<std::string_view, 8> kNames{"forward", "shadow", "shadow_cube", "shadow_cube_instanced", "shadow_cube_face", "compute", "gbuffer", "motion"};
};
template <>
struct EnumNames<describe::ParamType> {
    static constexpr std::array<std::string_view, 10> kNames{"float", "int", "bool", "vec2", "vec3", "vec4", "color", "mat4", "texture2d", "texture_cube"};
};
template <>
struct EnumNames<describe::Filter> {
    static constexpr std::array<std::string_view, 3> kNames{"nearest", "linear", "trilinear"};
};
template <>
struct EnumNames<describe::Wrap> {
    static constexpr std::array<std::string_view, 3> kNames{"repeat", "clamp", "mirror"};
};
template <>
struct EnumNames<describe::UiHint> {
    static constexpr std::array<std::string_view, 6> kNames{"auto", "slider", "drag", "color", "checkbox", "hidden"};
};
template <>
struct EnumNames<describe::EngineBinding> {
    static constexpr std::array<std::string_view, 12> kNames{"none",
                                                             "camera.focus_distance",
                                                             "camera.focus_range",
                                                             "camera.coc_scale",
                                                             "model.base_color_map",
                                                             "model.has_base_color_map",
                                                             "model.normal_map",
                                                             "model.has_normal_map",
                                                             "model.occlusion_map",
                                                             "model.has_occlusion_map",
                                                             "model.roughness_map",
                                                             "model.has_roughness_map"};
};
template <>
struct EnumNames<describe::EffectKind> {
    static constexpr std::array<std::string_view, 2> kNames{"surface", "post"};
};
template <>
struct EnumNames<describe::AxisType> {
    static constexpr std::array<std::string_view, 3> kNames{"bool", "enum", "int"};
};
}  // namespace tessera
