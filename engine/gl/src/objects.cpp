#include "tessera/gl/objects.hpp"

#include <string>

namespace tessera::gl {

void labelObject(GLenum identifier, GLuint id, std::string_view label) {
    if (id == 0 || label.empty() || !glObjectLabel) return;
    glObjectLabel(identifier, id, static_cast<GLsizei>(label.size()), label.data());
}

namespace {
template <typename Create>
GLuint createOne(Create create) {
    GLuint id = 0;
    create(&id);
    return id;
}
}  // namespace

Buffer::Buffer(std::string_view label, std::size_t bytes, const void* data)
    : Handle(createOne([](GLuint* id) { glCreateBuffers(1, id); })), mSize(bytes) {
    // Zero-sized storage is an error in GL; keep one byte so empty meshes still have a valid object.
    glNamedBufferStorage(mId, static_cast<GLsizeiptr>(bytes == 0 ? 1 : bytes), data, GL_DYNAMIC_STORAGE_BIT);
    setLabel(label);
}

void Buffer::update(std::size_t offset, std::size_t bytes, const void* data) const {
    if (bytes == 0) return;
    glNamedBufferSubData(mId, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
}

VertexArray::VertexArray(std::string_view label) : Handle(createOne([](GLuint* id) { glCreateVertexArrays(1, id); })) {
    setLabel(label);
}

void VertexArray::attribute(GLuint location, GLint components, GLuint offset) const {
    glEnableVertexArrayAttrib(mId, location);
    glVertexArrayAttribFormat(mId, location, components, GL_FLOAT, GL_FALSE, offset);
    glVertexArrayAttribBinding(mId, location, 0);
}

void VertexArray::vertexBuffer(const Buffer& buffer, GLsizei stride) const {
    glVertexArrayVertexBuffer(mId, 0, buffer.id(), 0, stride);
}

void VertexArray::indexBuffer(const Buffer& buffer) const { glVertexArrayElementBuffer(mId, buffer.id()); }

Texture::Texture(std::string_view label, GLenum target, GLenum internalFormat, int width, int height, int levels, int layers)
    : Handle(createOne([target](GLuint* id) { glCreateTextures(target, 1, id); })),
      mTarget(target),
      mInternalFormat(internalFormat),
      mWidth(width),
      mHeight(height),
      mLevels(levels) {
    switch (target) {
        case GL_TEXTURE_2D_ARRAY: glTextureStorage3D(mId, levels, internalFormat, width, height, layers); break;
        case GL_TEXTURE_CUBE_MAP_ARRAY: glTextureStorage3D(mId, levels, internalFormat, width, height, layers * 6); break;
        default: glTextureStorage2D(mId, levels, internalFormat, width, height); break;
    }
    setLabel(label);
}

void Texture::upload(int level, int width, int height, GLenum format, GLenum type, const void* pixels) const {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // our images are tightly packed
    glTextureSubImage2D(mId, level, 0, 0, width, height, format, type, pixels);
}

void Texture::generateMipmaps() const { glGenerateTextureMipmap(mId); }
void Texture::parameter(GLenum name, GLint value) const { glTextureParameteri(mId, name, value); }

Sampler::Sampler(std::string_view label) : Handle(createOne([](GLuint* id) { glCreateSamplers(1, id); })) { setLabel(label); }
void Sampler::parameter(GLenum name, GLint value) const { glSamplerParameteri(mId, name, value); }
void Sampler::parameterf(GLenum name, GLfloat value) const { glSamplerParameterf(mId, name, value); }

Framebuffer::Framebuffer(std::string_view label) : Handle(createOne([](GLuint* id) { glCreateFramebuffers(1, id); })) {
    setLabel(label);
}
void Framebuffer::attach(GLenum attachment, const Texture& texture, int level) const {
    glNamedFramebufferTexture(mId, attachment, texture.id(), level);
}
void Framebuffer::attachLayer(GLenum attachment, const Texture& texture, int level, int layer) const {
    glNamedFramebufferTextureLayer(mId, attachment, texture.id(), level, layer);
}
void Framebuffer::drawBuffers(std::span<const GLenum> buffers) const {
    if (buffers.empty()) {
        glNamedFramebufferDrawBuffer(mId, GL_NONE);
        glNamedFramebufferReadBuffer(mId, GL_NONE);
        return;
    }
    glNamedFramebufferDrawBuffers(mId, static_cast<GLsizei>(buffers.size()), buffers.data());
}
GLenum Framebuffer::status() const { return glCheckNamedFramebufferStatus(mId, GL_FRAMEBUFFER); }

Shader::Shader(std::string_view label, GLenum stage) : Handle(glCreateShader(stage)) { setLabel(label); }

bool Shader::compile(std::string_view source, std::string& log) const {
    const char* text = source.data();
    const GLint length = static_cast<GLint>(source.size());
    glShaderSource(mId, 1, &text, &length);
    glCompileShader(mId);
    GLint ok = GL_FALSE;
    glGetShaderiv(mId, GL_COMPILE_STATUS, &ok);
    GLint logLength = 0;
    glGetShaderiv(mId, GL_INFO_LOG_LENGTH, &logLength);
    log.assign(static_cast<std::size_t>(logLength > 0 ? logLength : 0), '\0');
    if (logLength > 0) glGetShaderInfoLog(mId, logLength, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    return ok == GL_TRUE;
}

Program::Program(std::string_view label) : Handle(glCreateProgram()) { setLabel(label); }
void Program::attach(const Shader& shader) const { glAttachShader(mId, shader.id()); }

bool Program::link(std::string& log) const {
    glLinkProgram(mId);
    GLint ok = GL_FALSE;
    glGetProgramiv(mId, GL_LINK_STATUS, &ok);
    GLint logLength = 0;
    glGetProgramiv(mId, GL_INFO_LOG_LENGTH, &logLength);
    log.assign(static_cast<std::size_t>(logLength > 0 ? logLength : 0), '\0');
    if (logLength > 0) glGetProgramInfoLog(mId, logLength, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    return ok == GL_TRUE;
}

Query::Query(std::string_view label, GLenum target) : Handle(createOne([target](GLuint* id) { glCreateQueries(target, 1, id); })) {
    setLabel(label);
}

DebugGroup::DebugGroup(std::string_view name) {
    if (glPushDebugGroup) glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, static_cast<GLsizei>(name.size()), name.data());
}
DebugGroup::~DebugGroup() {
    if (glPopDebugGroup) glPopDebugGroup();
}

}  // namespace tessera::gl
