#pragma once
// What a linked program exposes, read through glGetProgramResource*: its uniforms (with block offsets and
// strides) and uniform blocks.
#include <string>
#include <vector>

#include "tessera/gl/objects.hpp"

namespace tessera::gl {

struct UniformInfo {
    std::string name;  // array uniforms without the "[0]" suffix
    GLenum type = 0;
    GLint location = -1;
    GLint blockIndex = -1;
    GLint offset = -1;
    GLint arraySize = 1;
    GLint arrayStride = 0;
    GLint matrixStride = 0;
};

struct BlockInfo {
    std::string name;
    GLint index = -1;
    GLint dataSize = 0;
};

struct ProgramInterface {
    std::vector<UniformInfo> uniforms;
    std::vector<BlockInfo> blocks;
    [[nodiscard]] const UniformInfo* uniform(const std::string& name) const;
    [[nodiscard]] const BlockInfo* block(const std::string& name) const;
};

[[nodiscard]] ProgramInterface reflect(const Program& program);

}  // namespace tessera::gl
