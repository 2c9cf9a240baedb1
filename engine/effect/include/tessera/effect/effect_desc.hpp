#pragma once
// The validated, defaults-resolved description of an effect: plain data, no GL objects.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "tessera/core/result.hpp"
#include "tessera/gl/render_state.hpp"

namespace tessera::effect {

enum class Stage { Vertex, TessControl, TessEvaluation, Geometry, Fragment, Compute };
inline constexpr std::size_t kStageCount = 6;
[[nodiscard]] const char* stageKey(Stage stage);  // "vertex", "tess_control", ...

// Pass variants. The three cube methods route the same geometry to the 6 faces of a cube map:
// a layered geometry stage (ShadowCube), gl_Layer from the last vertex stage of an instanced draw
// (ShadowCubeInstanced), or one face per draw (ShadowCubeFace, the six-pass fallback).
enum class PassKind { Forward, Shadow, ShadowCube, ShadowCubeInstanced, ShadowCubeFace };
inline constexpr std::size_t kPassKindCount = 5;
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
};

enum class UiHint { Auto, Slider, Drag, Color, Checkbox, Hidden };

struct ParameterDesc {
    std::string name;
    SourcePos pos;
    ParamType type = ParamType::Float;
    int arraySize = 0;                // > 0: a GLSL array of that many elements (e.g. ocean waves)
    std::vector<float> defaultValue;  // paramComponents(type) * max(1, arraySize) floats; ints and bools stored as floats
    bool hasRange = false;
    float rangeMin = 0.0f;
    float rangeMax = 1.0f;
    UiHint ui = UiHint::Auto;
    std::string description;
    std::string define;       // non-empty: a compile-time switch (#define NAME value), not a uniform
    std::string texture;      // textures: default file or builtin ("white", "black", "flat_normal")
    bool srgb = false;
    SamplerDesc sampler;
    // Textures: a Gaussian-smoothed copy computed once when the image or these parameters change
    // (`smoothing: {enabled: BOOL_PARAM, radius: INT_PARAM}`), e.g. the terrain's heightmap smoothing.
    std::string smoothEnabled;
    std::string smoothRadius;
};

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
    std::optional<gl::RenderState> state;
};

enum class EffectKind { Surface, Post };

struct EffectDesc {
    std::string path;  // as shown in diagnostics
    SourcePos pos;
    EffectKind kind = EffectKind::Surface;
    bool animated = false;  // geometry moves with time: shadow maps holding it are re-rendered every frame
    StageSet stages;
    int patchVertices = 0;  // > 0 when tessellation stages are present
    std::vector<Define> defines;
    gl::RenderState state;
    std::vector<ParameterDesc> parameters;
    std::array<std::optional<PassOverride>, kPassKindCount> passes;

    [[nodiscard]] const ParameterDesc* parameter(const std::string& name) const;
    [[nodiscard]] bool hasStage(Stage s) const { return stages[static_cast<std::size_t>(s)].has_value(); }
    [[nodiscard]] bool tessellated() const { return hasStage(Stage::TessEvaluation); }
};

// What one pass variant compiles: resolved stages (engine stages filled in), defines and state.
struct VariantDesc {
    PassKind pass = PassKind::Forward;
    StageSet stages;
    std::vector<Define> defines;
    gl::RenderState state;
    int patchVertices = 0;
    bool needsViewportLayer = false;  // ShadowCubeInstanced writes gl_Layer outside a geometry stage
};

// Pass variants an effect has: post effects only forward; surfaces forward + every shadow variant not disabled.
[[nodiscard]] std::vector<PassKind> variantsOf(const EffectDesc& effect);
// Derives a pass variant by rule from the forward stages unless the effect overrides it.
// Fails (with the override's position) when e.g. a layered cube pass would need a second geometry stage.
[[nodiscard]] Result<VariantDesc> resolveVariant(const EffectDesc& effect, PassKind pass);

}  // namespace tessera::effect
