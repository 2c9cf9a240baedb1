#pragma once
// Fixed-function state as an effect declares it: plain values, no GL. engine/effect turns it into the GL
// state the tracker applies (effect/program.hpp, rasterState).
#include <array>
#include <optional>
#include <string_view>

#include "tessera/core/enum_names.hpp"

namespace tessera::describe {

enum class CullMode { None, Back, Front };
enum class DepthTest { Off, Less, LessEqual, Equal, Greater, Always };
enum class BlendMode { Off, Alpha, Add, Multiply, Premultiplied };

struct RenderState {
    CullMode cull = CullMode::Back;
    DepthTest depthTest = DepthTest::Less;
    bool depthWrite = true;
    BlendMode blend = BlendMode::Off;
    float polygonOffsetFactor = 0.0f;  // both zero: polygon offset disabled
    float polygonOffsetUnits = 0.0f;
    bool wireframe = false;
    bool colorWrite = true;
    // Fragments past the near or far plane are kept, their depth clamped to it (GL_DEPTH_CLAMP): geometry that
    // runs to the horizon (the ocean) is drawn beyond the camera's far plane.
    bool depthClamp = false;
    // The fragment's alpha becomes a sample coverage mask on multisampled targets (masked foliage, fences);
    // on single-sample targets GL ignores it.
    bool alphaToCoverage = false;

    bool operator==(const RenderState&) const = default;
};

// The fields one `state:` block names. The rest come from the state it is written over (the defaults resolve
// an effect's over RenderState{} and a pass's over the effect's), so parsing needs no base.
struct RenderStateOverride {
    std::optional<CullMode> cull;
    std::optional<DepthTest> depthTest;
    std::optional<bool> depthWrite;
    std::optional<BlendMode> blend;
    std::optional<std::array<float, 2>> polygonOffset;  // factor, units
    std::optional<bool> wireframe;
    std::optional<bool> depthClamp;
    std::optional<bool> alphaToCoverage;

    [[nodiscard]] RenderState over(RenderState base) const {
        if (cull) base.cull = *cull;
        if (depthTest) base.depthTest = *depthTest;
        if (depthWrite) base.depthWrite = *depthWrite;
        if (blend) base.blend = *blend;
        if (polygonOffset) {
            base.polygonOffsetFactor = (*polygonOffset)[0];
            base.polygonOffsetUnits = (*polygonOffset)[1];
        }
        if (wireframe) base.wireframe = *wireframe;
        if (depthClamp) base.depthClamp = *depthClamp;
        if (alphaToCoverage) base.alphaToCoverage = *alphaToCoverage;
        return base;
    }
};

}  // namespace tessera::describe

namespace tessera {
template <>
struct EnumNames<describe::CullMode> {
    static constexpr std::array<std::string_view, 3> kNames{"none", "back", "front"};
};
template <>
struct EnumNames<describe::DepthTest> {
    static constexpr std::array<std::string_view, 6> kNames{"off", "less", "lequal", "equal", "greater", "always"};
};
template <>
struct EnumNames<describe::BlendMode> {
    static constexpr std::array<std::string_view, 5> kNames{"off", "alpha", "add", "multiply", "premultiplied"};
};
}  // namespace tessera
