#pragma once
// The material uniform block, generated from an effect's parameter list: the std140 layout is computed here,
// once, and emitted into every stage's preprocessed source (so no shader declares `uniform Material`), and
// the same layout tells materials where to write each value. No GL.
#include <string>
#include <vector>

#include "tessera/describe/effect_desc.hpp"

namespace tessera::effect {

struct BlockMember {
    std::string name;
    describe::ParamType type = describe::ParamType::Float;
    int arraySize = 0;     // 0: not an array
    int offset = 0;        // bytes from the block's start
    int arrayStride = 0;   // bytes between array elements (0 when not an array)
    int matrixStride = 0;  // bytes between mat4 columns
    int parameter = -1;    // index in EffectDesc::parameters
};

struct MaterialLayout {
    std::vector<BlockMember> members;  // in declaration order
    int size = 0;                      // bytes, a multiple of 16
    [[nodiscard]] const BlockMember* member(const std::string& name) const;
};

// Every numeric parameter that is not a compile-time switch, in declaration order, laid out by std140.
[[nodiscard]] MaterialLayout materialLayout(const describe::EffectDesc& effect);
// `layout(std140) uniform Material { layout(offset = N) TYPE NAME[SIZE]; ... };` (empty without members).
[[nodiscard]] std::string materialBlockSource(const MaterialLayout& layout);
// The GLSL type of a numeric parameter type ("vec3" for colours).
[[nodiscard]] const char* glslType(describe::ParamType type);

}  // namespace tessera::effect
