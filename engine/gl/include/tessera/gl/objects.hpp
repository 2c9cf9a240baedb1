#pragma once
// RAII wrappers for GL 4.5 objects, created with DSA (glCreate*). Construct with a label to create;
// default construction makes an empty handle. See handle.hpp for ownership rules.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "tessera/gl/handle.hpp"

namespace tessera::gl {

struct BufferTraits {
    static constexpr ObjectKind kKind = ObjectKind::Buffer;
    static constexpr GLenum kLabelIdentifier = GL_BUFFER;
    static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};
struct VertexArrayTraits {
    static constexpr ObjectKind kKind = ObjectKind::VertexArray;
    static constexpr GLenum kLabelIdentifier = GL_VERTEX_ARRAY;
    static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};
struct TextureTraits {
    static constexpr ObjectKind kKind = ObjectKind::Texture;
    static constexpr GLenum kLabelIdentifier = GL_TEXTURE;
    static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};
struct SamplerTraits {
    static constexpr ObjectKind kKind = ObjectKind::Sampler;
    static constexpr GLenum kLabelIdentifier = GL_SAMPLER;
    static void destroy(GLuint id) { glDeleteSamplers(1, &id); }
};
struct FramebufferTraits {
    static constexpr ObjectKind kKind = ObjectKind::Framebuffer;
    static constexpr GLenum kLabelIdentifier = GL_FRAMEBUFFER;
    static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};
struct ShaderTraits {
    static constexpr ObjectKind kKind = ObjectKind::Other;
    static constexpr GLenum kLabelIdentifier = GL_SHADER;
    static void destroy(GLuint id) { glDeleteShader(id); }
};
struct ProgramTraits {
    static constexpr ObjectKind kKind = ObjectKind::Program;
    static constexpr GLenum kLabelIdentifier = GL_PROGRAM;
    static void destroy(GLuint id) { glDeleteProgram(id); }
};
struct QueryTraits {
    static constexpr ObjectKind kKind = ObjectKind::Other;
    static constexpr GLenum kLabelIdentifier = GL_QUERY;
    static void destroy(GLuint id) { glDeleteQueries(1, &id); }
};

class Buffer : public Handle<BufferTraits> {
public:
    Buffer() = default;
    // Immutable storage (glNamedBufferStorage); DYNAMIC_STORAGE so it can be updated with update().
    Buffer(std::string_view label, std::size_t bytes, const void* data = nullptr);
    template <typename T>
    Buffer(std::string_view label, std::span<const T> items) : Buffer(label, items.size_bytes(), items.data()) {}
    void update(std::size_t offset, std::size_t bytes, const void* data) const;
    // Reads back (waits for the GPU): tools and tests only.
    void read(std::size_t offset, std::size_t bytes, void* data) const;
    [[nodiscard]] std::size_t size() const { return mSize; }
    // Immutable storage mapped once for writing, persistently and coherently (glMapNamedBufferRange with
    // MAP_PERSISTENT | MAP_COHERENT): the CPU writes through mapped() with no GL call; fences keep it from
    // writing what the GPU still reads.
    [[nodiscard]] static Buffer persistent(std::string_view label, std::size_t bytes);
    [[nodiscard]] std::uint8_t* mapped() const { return mMapped; }

private:
    std::size_t mSize = 0;
    std::uint8_t* mMapped = nullptr;  // unmapped with the buffer's deletion
};

// A fence (glFenceSync): wait() blocks until the GPU passed the commands issued before it.
class Fence {
public:
    Fence() = default;
    ~Fence();
    Fence(const Fence&) = delete;
    Fence& operator=(const Fence&) = delete;
    Fence(Fence&& other) noexcept : mSync(other.mSync) { other.mSync = nullptr; }
    Fence& operator=(Fence&& other) noexcept;
    void place();                 // a new fence after the commands issued so far (replaces the old one)
    void wait();                  // blocks until it signalled (flushing first); no-op when none was placed
    [[nodiscard]] bool placed() const { return mSync != nullptr; }
    // True once the GPU passed it (or none was placed); never blocks.
    [[nodiscard]] bool signalled() const;

private:
    GLsync mSync = nullptr;
};

class VertexArray : public Handle<VertexArrayTraits> {
public:
    VertexArray() = default;
    explicit VertexArray(std::string_view label);
    // Float attribute `location` read from binding 0 at `offset` within a vertex of `stride` bytes.
    void attribute(GLuint location, GLint components, GLuint offset) const;
    void vertexBuffer(const Buffer& buffer, GLsizei stride) const;
    void indexBuffer(const Buffer& buffer) const;
    // Unsigned integer attribute `location` read once per instance (divisor 1) from binding 1 - the engine's
    // per-instance object index.
    void instanceAttribute(GLuint location, const Buffer& buffer) const;
    // Points binding 1 (the per-instance attribute) at another buffer.
    void instanceBuffer(const Buffer& buffer) const;
    // A second per-vertex stream (binding 2, `stride` bytes a vertex): skinning's joints and weights.
    void secondVertexBuffer(const Buffer& buffer, GLsizei stride) const;
    // Attribute `location` read from binding 2: `type` GL_FLOAT (as floats) or an integer type (as integers, uvec).
    void secondAttribute(GLuint location, GLint components, GLenum type, GLuint offset) const;
};

class Texture : public Handle<TextureTraits> {
public:
    Texture() = default;
    // target: GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_2D_ARRAY, GL_TEXTURE_CUBE_MAP_ARRAY.
    // For 2D arrays `layers` is the layer count; for cube arrays it is the cube count. GL_TEXTURE_2D_MULTISAMPLE:
    // `layers` is the sample count (fixed sample locations), `levels` must be 1.
    Texture(std::string_view label, GLenum target, GLenum internalFormat, int width, int height, int levels = 1, int layers = 1);
    void upload(int level, int width, int height, GLenum format, GLenum type, const void* pixels) const;
    void generateMipmaps() const;
    void parameter(GLenum name, GLint value) const;
    // Level 0 of every layer set to `value`: depth for depth formats, else every channel.
    void clear(float value) const;
    // Level 0 of layers [first, first + count) (cube arrays count faces) set to a depth value.
    void clearDepthLayers(int first, int count, float depth) const;
    // Every level (every face and layer) set to one colour.
    void clearColor(const float rgba[4]) const;
    // Level 0 read back (pack alignment 1), rows bottom first as GL stores them.
    void read(GLenum format, GLenum type, std::size_t bytes, void* out) const { readLevel(0, format, type, bytes, out); }
    // One level read back; a cube map gives its six faces in GL's order, one after the other.
    void readLevel(int level, GLenum format, GLenum type, std::size_t bytes, void* out) const;
    // Copies level `fromLevel` of `from` (same size there, every face or layer) into level `toLevel`.
    void copyLevelFrom(const Texture& from, int fromLevel, int toLevel) const;
    [[nodiscard]] GLenum target() const { return mTarget; }
    [[nodiscard]] GLenum internalFormat() const { return mInternalFormat; }
    [[nodiscard]] int width() const { return mWidth; }
    [[nodiscard]] int height() const { return mHeight; }
    [[nodiscard]] int levels() const { return mLevels; }

private:
    GLenum mTarget = GL_TEXTURE_2D;
    GLenum mInternalFormat = GL_RGBA8;
    int mWidth = 0;
    int mHeight = 0;
    int mLevels = 1;
};

class Sampler : public Handle<SamplerTraits> {
public:
    Sampler() = default;
    explicit Sampler(std::string_view label);
    void parameter(GLenum name, GLint value) const;
    void parameterf(GLenum name, GLfloat value) const;
};

class Framebuffer : public Handle<FramebufferTraits> {
public:
    Framebuffer() = default;
    explicit Framebuffer(std::string_view label);
    void attach(GLenum attachment, const Texture& texture, int level = 0) const;
    void attachLayer(GLenum attachment, const Texture& texture, int level, int layer) const;
    void drawBuffers(std::span<const GLenum> buffers) const;
    // GL_FRAMEBUFFER_COMPLETE or the status enum.
    [[nodiscard]] GLenum status() const;
    void clearColor(const float rgba[4], int drawBuffer = 0) const;  // obeys the colour write mask
    void clearDepth(float depth) const;          // obeys the depth write mask
    // Copies [0, from size) into [0, to size) of `to` (0: the default framebuffer).
    void blitTo(GLuint to, int fromWidth, int fromHeight, int toWidth, int toHeight, GLbitfield mask, GLenum filter) const;
};

// The window's framebuffer (id 0): cleared, filled and read back through these.
void clearDefaultFramebuffer(const float rgba[4]);
// The back buffer as RGBA8, rows bottom first.
void readDefaultFramebuffer(int width, int height, std::uint8_t* rgba);

class Shader : public Handle<ShaderTraits> {
public:
    Shader() = default;
    Shader(std::string_view label, GLenum stage);
    // Compiles; on failure returns false and fills `log`.
    bool compile(std::string_view source, std::string& log) const;
};

class Program : public Handle<ProgramTraits> {
public:
    Program() = default;
    explicit Program(std::string_view label);
    void attach(const Shader& shader) const;
    bool link(std::string& log) const;
    [[nodiscard]] bool linked() const;
    void setUniform(GLint location, int value) const;
    void setUniform(GLint location, std::span<const int> values) const;
    void bindUniformBlock(GLuint blockIndex, GLuint binding) const;
    // Program binaries (the program cache): ask before linking that the binary be kept.
    void makeBinaryRetrievable() const;
    [[nodiscard]] std::vector<std::uint8_t> binary(GLenum& format) const;
    // Replaces the program with a binary; false when the driver refuses it (then link from source).
    bool loadBinary(GLenum format, std::span<const std::uint8_t> data) const;
};

class Query : public Handle<QueryTraits> {
public:
    Query() = default;
    Query(std::string_view label, GLenum target);
    void begin() const;
    void end() const;
    [[nodiscard]] bool available() const;
    [[nodiscard]] std::uint64_t result() const;  // waits when not available

private:
    GLenum mTarget = GL_TIME_ELAPSED;
};

// Pushes a debug group for the lifetime of the object so captures show pass names.
class DebugGroup {
public:
    explicit DebugGroup(std::string_view name);
    ~DebugGroup();
    DebugGroup(const DebugGroup&) = delete;
    DebugGroup& operator=(const DebugGroup&) = delete;
};

}  // namespace tessera::gl
