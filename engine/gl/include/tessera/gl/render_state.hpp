#pragma once
// Fixed-function state an effect declares, and the one tracker through which every bind goes
// (redundant calls dropped). Invalidate after foreign code (ImGui's backend) touched GL state.
#include <array>
#include <cstdint>

#include <glad/gl.h>

#include "tessera/core/enum_names.hpp"

namespace tessera::gl {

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

    bool operator==(const RenderState&) const = default;
};

class StateTracker {
public:
    static constexpr int kMaxTextureUnits = 32;
    static constexpr int kMaxUniformBindings = 16;

    void apply(const RenderState& state);
    void useProgram(GLuint program);
    void bindVertexArray(GLuint vertexArray);
    void bindTexture(int unit, GLuint texture);
    void bindSampler(int unit, GLuint sampler);
    void bindUniformBuffer(int binding, GLuint buffer, GLintptr offset, GLsizeiptr size);
    void bindFramebuffer(GLuint framebuffer);
    void viewport(int x, int y, int width, int height);
    void setPatchVertices(int count);
    // Image unit `unit` for a compute stage's writes (level 0, layer 0).
    void bindImage(int unit, GLuint texture, GLenum access, GLenum format);
    // Forget everything known: the next call of each kind reaches GL.
    void invalidate();

    // Work, issued through the same object that tracks what is bound (one per context).
    void drawElements(GLenum mode, GLsizei indexCount, GLsizei instances);  // 32-bit indices from offset 0
    void drawArrays(GLenum mode, GLsizei vertexCount);
    void dispatch(GLuint groupsX, GLuint groupsY, GLuint groupsZ);
    void memoryBarrier(GLbitfield barriers);

    [[nodiscard]] int redundantCallsDropped() const { return mDropped; }

private:
    bool mStateKnown = false;
    RenderState mState;
    GLuint mProgram = ~0u;
    GLuint mVertexArray = ~0u;
    GLuint mFramebuffer = ~0u;
    int mPatchVertices = -1;
    std::array<int, 4> mViewport{-1, -1, -1, -1};
    std::array<GLuint, kMaxTextureUnits> mTextures{};
    std::array<GLuint, kMaxTextureUnits> mSamplers{};
    struct UniformBinding {
        GLuint buffer = ~0u;
        GLintptr offset = -1;
        GLsizeiptr size = -1;
    };
    std::array<UniformBinding, kMaxUniformBindings> mUniforms{};
    struct ImageBinding {
        GLuint texture = ~0u;
        GLenum access = 0;
        GLenum format = 0;
    };
    static constexpr int kMaxImageUnits = 8;
    std::array<ImageBinding, kMaxImageUnits> mImages{};
    int mDropped = 0;
};

}  // namespace tessera::gl

namespace tessera {
template <>
struct EnumNames<gl::CullMode> {
    static constexpr std::array<std::string_view, 3> kNames{"none", "back", "front"};
};
template <>
struct EnumNames<gl::DepthTest> {
    static constexpr std::array<std::string_view, 6> kNames{"off", "less", "lequal", "equal", "greater", "always"};
};
template <>
struct EnumNames<gl::BlendMode> {
    static constexpr std::array<std::string_view, 5> kNames{"off", "alpha", "add", "multiply", "premultiplied"};
};
}  // namespace tessera
