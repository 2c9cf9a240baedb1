#include "tessera/gl/objects.hpp"

#include <algorithm>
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

void Buffer::read(std::size_t offset, std::size_t bytes, void* data) const {
    if (bytes == 0) return;
    glGetNamedBufferSubData(mId, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
}

Buffer Buffer::persistent(std::string_view label, std::size_t bytes) {
    Buffer b;
    glCreateBuffers(1, &b.mId);
    b.mSize = bytes;
    const GLbitfield flags = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
    glNamedBufferStorage(b.mId, static_cast<GLsizeiptr>(bytes == 0 ? 1 : bytes), nullptr, flags);
    b.mMapped = static_cast<std::uint8_t*>(glMapNamedBufferRange(b.mId, 0, static_cast<GLsizeiptr>(bytes == 0 ? 1 : bytes), flags));
    b.setLabel(label);
    return b;
}

Fence::~Fence() {
    if (mSync) glDeleteSync(mSync);
}

Fence& Fence::operator=(Fence&& other) noexcept {
    if (this != &other) {
        if (mSync) glDeleteSync(mSync);
        mSync = other.mSync;
        other.mSync = nullptr;
    }
    return *this;
}

void Fence::place() {
    if (mSync) glDeleteSync(mSync);
    mSync = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
}

void Fence::wait() {
    if (!mSync) return;
    GLenum result = glClientWaitSync(mSync, GL_SYNC_FLUSH_COMMANDS_BIT, 0);
    while (result == GL_TIMEOUT_EXPIRED) result = glClientWaitSync(mSync, GL_SYNC_FLUSH_COMMANDS_BIT, 1'000'000'000ull);
    glDeleteSync(mSync);
    mSync = nullptr;
}

bool Fence::signalled() const {
    if (!mSync) return true;
    GLint status = GL_UNSIGNALED;
    glGetSynciv(mSync, GL_SYNC_STATUS, 1, nullptr, &status);
    return status == GL_SIGNALED;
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

void VertexArray::instanceAttribute(GLuint location, const Buffer& buffer) const {
    glEnableVertexArrayAttrib(mId, location);
    glVertexArrayAttribIFormat(mId, location, 1, GL_UNSIGNED_INT, 0);
    glVertexArrayAttribBinding(mId, location, 1);
    instanceBuffer(buffer);
    glVertexArrayBindingDivisor(mId, 1, 1);
}

void VertexArray::instanceBuffer(const Buffer& buffer) const { glVertexArrayVertexBuffer(mId, 1, buffer.id(), 0, sizeof(std::uint32_t)); }

void VertexArray::secondVertexBuffer(const Buffer& buffer, GLsizei stride) const { glVertexArrayVertexBuffer(mId, 2, buffer.id(), 0, stride); }

void VertexArray::secondAttribute(GLuint location, GLint components, GLenum type, GLuint offset) const {
    glEnableVertexArrayAttrib(mId, location);
    if (type == GL_FLOAT) glVertexArrayAttribFormat(mId, location, components, GL_FLOAT, GL_FALSE, offset);
    else glVertexArrayAttribIFormat(mId, location, components, type, offset);
    glVertexArrayAttribBinding(mId, location, 2);
}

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
        case GL_TEXTURE_2D_MULTISAMPLE: glTextureStorage2DMultisample(mId, layers, internalFormat, width, height, GL_TRUE); break;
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

namespace {
bool isDepthFormat(GLenum internalFormat) {
    return internalFormat == GL_DEPTH_COMPONENT32F || internalFormat == GL_DEPTH_COMPONENT24 || internalFormat == GL_DEPTH_COMPONENT16 ||
           internalFormat == GL_DEPTH_COMPONENT32;
}
}  // namespace

void Texture::clear(float value) const {
    if (isDepthFormat(mInternalFormat)) {
        glClearTexImage(mId, 0, GL_DEPTH_COMPONENT, GL_FLOAT, &value);
        return;
    }
    const float rgba[4] = {value, value, value, value};
    glClearTexImage(mId, 0, GL_RGBA, GL_FLOAT, rgba);
}

void Texture::clearDepthLayers(int first, int count, float depth) const {
    glClearTexSubImage(mId, 0, 0, 0, first, mWidth, mHeight, count, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
}

void Texture::clearColor(const float rgba[4]) const {
    for (int level = 0; level < mLevels; ++level) glClearTexImage(mId, level, GL_RGBA, GL_FLOAT, rgba);
}

void Texture::readLevel(int level, GLenum format, GLenum type, std::size_t bytes, void* out) const {
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(mId, level, format, type, static_cast<GLsizei>(bytes), out);
}

void Texture::copyLevelFrom(const Texture& from, int fromLevel, int toLevel) const {
    const int w = std::max(1, from.width() >> fromLevel);
    const int h = std::max(1, from.height() >> fromLevel);
    GLint depth = 1;
    glGetTextureLevelParameteriv(from.id(), fromLevel, GL_TEXTURE_DEPTH, &depth);
    if (from.target() == GL_TEXTURE_CUBE_MAP) depth = 6;
    glCopyImageSubData(from.id(), from.target(), fromLevel, 0, 0, 0, mId, mTarget, toLevel, 0, 0, 0, w, h, depth);
}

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
void Framebuffer::clearColor(const float rgba[4], int drawBuffer) const { glClearNamedFramebufferfv(mId, GL_COLOR, drawBuffer, rgba); }
void Framebuffer::clearDepth(float depth) const { glClearNamedFramebufferfv(mId, GL_DEPTH, 0, &depth); }
void Framebuffer::blitTo(GLuint to, int fromWidth, int fromHeight, int toWidth, int toHeight, GLbitfield mask, GLenum filter) const {
    glBlitNamedFramebuffer(mId, to, 0, 0, fromWidth, fromHeight, 0, 0, toWidth, toHeight, mask, filter);
}

void clearDefaultFramebuffer(const float rgba[4]) { glClearNamedFramebufferfv(0, GL_COLOR, 0, rgba); }

void readDefaultFramebuffer(int width, int height, std::uint8_t* rgba) {
    glNamedFramebufferReadBuffer(0, GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
}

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

bool Program::linked() const {
    GLint ok = GL_FALSE;
    glGetProgramiv(mId, GL_LINK_STATUS, &ok);
    return ok == GL_TRUE;
}

void Program::setUniform(GLint location, int value) const { glProgramUniform1i(mId, location, value); }
void Program::setUniform(GLint location, std::span<const int> values) const {
    glProgramUniform1iv(mId, location, static_cast<GLsizei>(values.size()), values.data());
}
void Program::bindUniformBlock(GLuint blockIndex, GLuint binding) const { glUniformBlockBinding(mId, blockIndex, binding); }
void Program::makeBinaryRetrievable() const { glProgramParameteri(mId, GL_PROGRAM_BINARY_RETRIEVABLE_HINT, GL_TRUE); }

std::vector<std::uint8_t> Program::binary(GLenum& format) const {
    GLint length = 0;
    glGetProgramiv(mId, GL_PROGRAM_BINARY_LENGTH, &length);
    std::vector<std::uint8_t> data(static_cast<std::size_t>(std::max(length, 0)));
    format = 0;
    if (length > 0) glGetProgramBinary(mId, length, nullptr, &format, data.data());
    return data;
}

bool Program::loadBinary(GLenum format, std::span<const std::uint8_t> data) const {
    glProgramBinary(mId, format, data.data(), static_cast<GLsizei>(data.size()));
    return linked();
}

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

Query::Query(std::string_view label, GLenum target)
    : Handle(createOne([target](GLuint* id) { glCreateQueries(target, 1, id); })), mTarget(target) {
    setLabel(label);
}
void Query::begin() const { glBeginQuery(mTarget, mId); }
void Query::end() const { glEndQuery(mTarget); }
bool Query::available() const {
    GLint ready = GL_FALSE;
    glGetQueryObjectiv(mId, GL_QUERY_RESULT_AVAILABLE, &ready);
    return ready == GL_TRUE;
}
std::uint64_t Query::result() const {
    GLuint64 value = 0;
    glGetQueryObjectui64v(mId, GL_QUERY_RESULT, &value);
    return value;
}

DebugGroup::DebugGroup(std::string_view name) {
    if (glPushDebugGroup) glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, static_cast<GLsizei>(name.size()), name.data());
}
DebugGroup::~DebugGroup() {
    if (glPopDebugGroup) glPopDebugGroup();
}

}  // namespace tessera::gl
