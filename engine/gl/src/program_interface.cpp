#include "tessera/gl/program_interface.hpp"

#include "tessera/core/text.hpp"

namespace tessera::gl {

const UniformInfo* ProgramInterface::uniform(const std::string& name) const {
    for (const UniformInfo& u : uniforms)
        if (u.name == name) return &u;
    return nullptr;
}

const BlockInfo* ProgramInterface::block(const std::string& name) const {
    for (const BlockInfo& b : blocks)
        if (b.name == name) return &b;
    return nullptr;
}

namespace {
std::string resourceName(GLuint program, GLenum interface, GLint index, GLint length) {
    std::string name(static_cast<std::size_t>(length), '\0');
    glGetProgramResourceName(program, interface, static_cast<GLuint>(index), length, nullptr, name.data());
    while (!name.empty() && name.back() == '\0') name.pop_back();
    return name;
}
}  // namespace

ProgramInterface reflect(const Program& program) {
    ProgramInterface out;
    const GLuint id = program.id();
    GLint count = 0;
    glGetProgramInterfaceiv(id, GL_UNIFORM, GL_ACTIVE_RESOURCES, &count);
    const GLenum props[] = {GL_TYPE, GL_LOCATION, GL_BLOCK_INDEX, GL_OFFSET, GL_ARRAY_SIZE, GL_ARRAY_STRIDE, GL_MATRIX_STRIDE, GL_NAME_LENGTH};
    for (GLint i = 0; i < count; ++i) {
        GLint values[8] = {};
        glGetProgramResourceiv(id, GL_UNIFORM, static_cast<GLuint>(i), 8, props, 8, nullptr, values);
        std::string name = resourceName(id, GL_UNIFORM, i, values[7]);
        if (endsWith(name, "[0]")) name.resize(name.size() - 3);
        out.uniforms.push_back({name, static_cast<GLenum>(values[0]), values[1], values[2], values[3], values[4], values[5], values[6]});
    }
    glGetProgramInterfaceiv(id, GL_UNIFORM_BLOCK, GL_ACTIVE_RESOURCES, &count);
    const GLenum blockProps[] = {GL_BUFFER_DATA_SIZE, GL_NAME_LENGTH};
    for (GLint i = 0; i < count; ++i) {
        GLint values[2] = {};
        glGetProgramResourceiv(id, GL_UNIFORM_BLOCK, static_cast<GLuint>(i), 2, blockProps, 2, nullptr, values);
        out.blocks.push_back({resourceName(id, GL_UNIFORM_BLOCK, i, values[1]), i, values[0]});
    }
    return out;
}

}  // namespace tessera::gl
