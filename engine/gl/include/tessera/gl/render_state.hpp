#pragma once
// Fixed-function state in GL terms, and the one tracker through which every bind goes
// (redundant calls dropped). Invalidate after foreign code (ImGui's backend) touched GL state.
// Bindings are cached by GL name, and a deleted name may come back for the next object created: every object
// wrapper tells all live trackers when it deletes its object (forgetName in handle.hpp), so nothing cached
// outlives the object it named.
#include <array>
#include <optional>
#include <cstdint>

#include <glad/gl.h>

#include "tessera/gl/handle.hpp"


namespace tessera::gl {

// Fixed-function state in GL's own terms. Effects declare theirs as describe::RenderState; engine/effect
// converts it. The defaults are GL's usual 3D state: back faces culled, depth test LESS with writes, no blend.
struct RasterState {
    GLenum cullFace = GL_BACK;     // GL_NONE: culling off
    GLenum depthFunc = GL_LESS;    // GL_NONE: depth test off
    bool depthWrite = true;
    bool blend = false;
    GLenum blendSourceColor = GL_ONE, blendDestinationColor = GL_ZERO;
    GLenum blendSourceAlpha = GL_ONE, blendDestinationAlpha = GL_ZERO;
    float polygonOffsetFactor = 0.0f;  // both zero: polygon offset disabled
    float polygonOffsetUnits = 0.0f;
    bool wireframe = false;
    bool colorWrite = true;
    bool depthClamp = false;       // GL_DEPTH_CLAMP
    bool alphaToCoverage = false;  // GL_SAMPLE_ALPHA_TO_COVERAGE

    bool operator==(const RasterState&) const = default;
};

class StateTracker {
public:
    static constexpr int kMaxTextureUnits = 32;
    static constexpr int kMaxUniformBindings = 16;

    StateTracker();
    ~StateTracker();
    // Registered by address with the wrappers' deletion (forgetName): neither copied nor moved.
    StateTracker(const StateTracker&) = delete;
    StateTracker& operator=(const StateTracker&) = delete;

    void apply(const RasterState& state);
    void useProgram(GLuint program);
    void bindVertexArray(GLuint vertexArray);
    void bindTexture(int unit, GLuint texture);
    void bindSampler(int unit, GLuint sampler);
    void bindUniformBuffer(int binding, GLuint buffer, GLintptr offset, GLsizeiptr size);
    void bindFramebuffer(GLuint framebuffer);
    void viewport(int x, int y, int width, int height);
    // Draws limited to a box (x, y, width, height; GL's bottom-left origin), or, with none, not limited. Not
    // cached: the UI backend sets the scissor behind the tracker's back.
    void scissor(const std::optional<std::array<int, 4>>& box);
    void setPatchVertices(int count);
    // Image unit `unit` for a compute stage's writes: one level, layer 0, or every layer (a cube map's faces).
    void bindImage(int unit, GLuint texture, GLenum access, GLenum format, int level = 0, bool layered = false);
    // Forget everything known: the next call of each kind reaches GL.
    void invalidate();
    // Forget every binding of one object (it is being deleted): the next bind of that name reaches GL.
    void forget(ObjectKind kind, GLuint name);

    // Work, issued through the same object that tracks what is bound (one per context).
    // 32-bit indices from offset 0; instance attributes start at `baseInstance` (gl_InstanceID still counts from 0).
    // `firstIndex`: where in the element buffer the indices start (a level of detail after the mesh's own).
    void drawElements(GLenum mode, GLsizei indexCount, GLsizei instances, GLuint baseInstance = 0, GLuint firstIndex = 0);
    void bindStorageBuffer(int binding, GLuint buffer);
    // One indirect draw: the DrawElementsIndirectCommand at byte `offset` of `commands` (32-bit indices).
    void drawElementsIndirect(GLenum mode, GLuint commands, std::size_t offset);
    void drawArrays(GLenum mode, GLsizei vertexCount);
    void dispatch(GLuint groupsX, GLuint groupsY, GLuint groupsZ);
    void memoryBarrier(GLbitfield barriers);

    [[nodiscard]] int redundantCallsDropped() const { return mDropped; }

private:
    bool mStateKnown = false;
    RasterState mState;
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
    std::array<GLuint, 16> mStorage{};  // GL 4.5 guarantees 8 bindings; every device the engine runs on has 16 or more
    GLuint mIndirect = 0;
    struct ImageBinding {
        GLuint texture = ~0u;
        GLenum access = 0;
        GLenum format = 0;
        int level = 0;
        bool layered = false;
    };
    static constexpr int kMaxImageUnits = 8;
    std::array<ImageBinding, kMaxImageUnits> mImages{};
    int mDropped = 0;
};

}  // namespace tessera::gl
