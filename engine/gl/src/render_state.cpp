#include "tessera/gl/render_state.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "tessera/core/assert.hpp"

namespace tessera::gl {

namespace {
void setEnabled(GLenum capability, bool enabled) { enabled ? glEnable(capability) : glDisable(capability); }

// Every tracker alive, for forgetName. GL is driven from one thread. Never destroyed, so wrappers deleted during
// static destruction still find it.
std::vector<StateTracker*>& liveTrackers() {
    static auto* trackers = new std::vector<StateTracker*>();
    return *trackers;
}
}  // namespace

void forgetName(ObjectKind kind, GLuint name) {
    if (kind == ObjectKind::Other) return;
    for (StateTracker* tracker : liveTrackers()) tracker->forget(kind, name);
}

StateTracker::StateTracker() { liveTrackers().push_back(this); }
StateTracker::~StateTracker() { std::erase(liveTrackers(), this); }

void StateTracker::forget(ObjectKind kind, GLuint name) {
    // ~0u is "unknown": no real name, so the next bind of any object there reaches GL.
    auto unknownIfNamed = [name](GLuint& slot) {
        if (slot == name) slot = ~0u;
    };
    switch (kind) {
        case ObjectKind::Buffer:
            for (UniformBinding& u : mUniforms)
                if (u.buffer == name) u = UniformBinding{};
            std::for_each(mStorage.begin(), mStorage.end(), unknownIfNamed);
            unknownIfNamed(mIndirect);
            break;
        case ObjectKind::Texture:
            std::for_each(mTextures.begin(), mTextures.end(), unknownIfNamed);
            for (ImageBinding& image : mImages)
                if (image.texture == name) image = ImageBinding{};
            break;
        case ObjectKind::Sampler: std::for_each(mSamplers.begin(), mSamplers.end(), unknownIfNamed); break;
        case ObjectKind::Framebuffer: unknownIfNamed(mFramebuffer); break;
        case ObjectKind::VertexArray: unknownIfNamed(mVertexArray); break;
        case ObjectKind::Program: unknownIfNamed(mProgram); break;
        case ObjectKind::Other: break;
    }
}

void StateTracker::apply(const RasterState& s) {
    const bool all = !mStateKnown;
    if (!all && s == mState) {
        ++mDropped;
        return;
    }
    if (all || s.cullFace != mState.cullFace) {
        setEnabled(GL_CULL_FACE, s.cullFace != GL_NONE);
        if (s.cullFace != GL_NONE) glCullFace(s.cullFace);
    }
    if (all || s.depthFunc != mState.depthFunc) {
        setEnabled(GL_DEPTH_TEST, s.depthFunc != GL_NONE);
        glDepthFunc(s.depthFunc == GL_NONE ? GL_ALWAYS : s.depthFunc);
    }
    if (all || s.depthWrite != mState.depthWrite) glDepthMask(s.depthWrite ? GL_TRUE : GL_FALSE);
    if (all || s.blend != mState.blend) setEnabled(GL_BLEND, s.blend);
    if (s.blend && (all || !mState.blend || s.blendSourceColor != mState.blendSourceColor || s.blendDestinationColor != mState.blendDestinationColor ||
                    s.blendSourceAlpha != mState.blendSourceAlpha || s.blendDestinationAlpha != mState.blendDestinationAlpha))
        glBlendFuncSeparate(s.blendSourceColor, s.blendDestinationColor, s.blendSourceAlpha, s.blendDestinationAlpha);
    if (all || s.polygonOffsetFactor != mState.polygonOffsetFactor || s.polygonOffsetUnits != mState.polygonOffsetUnits) {
        const bool on = s.polygonOffsetFactor != 0.0f || s.polygonOffsetUnits != 0.0f;
        setEnabled(GL_POLYGON_OFFSET_FILL, on);
        if (on) glPolygonOffset(s.polygonOffsetFactor, s.polygonOffsetUnits);
    }
    if (all || s.wireframe != mState.wireframe) glPolygonMode(GL_FRONT_AND_BACK, s.wireframe ? GL_LINE : GL_FILL);
    if (all || s.colorWrite != mState.colorWrite) {
        const GLboolean on = s.colorWrite ? GL_TRUE : GL_FALSE;
        glColorMask(on, on, on, on);
    }
    if (all || s.depthClamp != mState.depthClamp) setEnabled(GL_DEPTH_CLAMP, s.depthClamp);
    if (all || s.alphaToCoverage != mState.alphaToCoverage) setEnabled(GL_SAMPLE_ALPHA_TO_COVERAGE, s.alphaToCoverage);
    mState = s;
    mStateKnown = true;
}

void StateTracker::useProgram(GLuint program) {
    if (program == mProgram) return void(++mDropped);
    glUseProgram(program);
    mProgram = program;
}

void StateTracker::bindVertexArray(GLuint vertexArray) {
    if (vertexArray == mVertexArray) return void(++mDropped);
    glBindVertexArray(vertexArray);
    mVertexArray = vertexArray;
}

void StateTracker::bindTexture(int unit, GLuint texture) {
    TESSERA_ASSERT(unit >= 0 && unit < kMaxTextureUnits);
    auto& slot = mTextures[static_cast<std::size_t>(unit)];
    if (slot == texture) return void(++mDropped);
    glBindTextureUnit(static_cast<GLuint>(unit), texture);
    slot = texture;
}

void StateTracker::bindSampler(int unit, GLuint sampler) {
    TESSERA_ASSERT(unit >= 0 && unit < kMaxTextureUnits);
    auto& slot = mSamplers[static_cast<std::size_t>(unit)];
    if (slot == sampler) return void(++mDropped);
    glBindSampler(static_cast<GLuint>(unit), sampler);
    slot = sampler;
}

void StateTracker::bindUniformBuffer(int binding, GLuint buffer, GLintptr offset, GLsizeiptr size) {
    TESSERA_ASSERT(binding >= 0 && binding < kMaxUniformBindings);
    auto& slot = mUniforms[static_cast<std::size_t>(binding)];
    if (slot.buffer == buffer && slot.offset == offset && slot.size == size) return void(++mDropped);
    glBindBufferRange(GL_UNIFORM_BUFFER, static_cast<GLuint>(binding), buffer, offset, size);
    slot = {buffer, offset, size};
}

void StateTracker::bindFramebuffer(GLuint framebuffer) {
    if (framebuffer == mFramebuffer) return void(++mDropped);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    mFramebuffer = framebuffer;
}

void StateTracker::viewport(int x, int y, int width, int height) {
    const std::array<int, 4> v{x, y, width, height};
    if (v == mViewport) return void(++mDropped);
    glViewport(x, y, width, height);
    mViewport = v;
}

void StateTracker::scissor(const std::optional<std::array<int, 4>>& box) {
    if (!box) {
        glDisable(GL_SCISSOR_TEST);
        return;
    }
    glEnable(GL_SCISSOR_TEST);
    glScissor((*box)[0], (*box)[1], (*box)[2], (*box)[3]);
}

void StateTracker::setPatchVertices(int count) {
    if (count == mPatchVertices) return void(++mDropped);
    glPatchParameteri(GL_PATCH_VERTICES, count);
    mPatchVertices = count;
}

void StateTracker::bindImage(int unit, GLuint texture, GLenum access, GLenum format, int level, bool layered) {
    TESSERA_ASSERT(unit >= 0 && unit < kMaxImageUnits);
    ImageBinding& b = mImages[static_cast<std::size_t>(unit)];
    if (b.texture == texture && b.access == access && b.format == format && b.level == level && b.layered == layered) return void(++mDropped);
    glBindImageTexture(static_cast<GLuint>(unit), texture, level, layered ? GL_TRUE : GL_FALSE, 0, access, format);
    b = {texture, access, format, level, layered};
}

void StateTracker::invalidate() {
    mStateKnown = false;
    mProgram = mVertexArray = mFramebuffer = ~0u;
    mPatchVertices = -1;
    mViewport = {-1, -1, -1, -1};
    mTextures.fill(~0u);
    mSamplers.fill(~0u);
    mUniforms.fill(UniformBinding{});
    mImages.fill(ImageBinding{});
    mStorage.fill(~0u);
    mIndirect = ~0u;
}

void StateTracker::drawElements(GLenum mode, GLsizei indexCount, GLsizei instances, GLuint baseInstance, GLuint firstIndex) {
    const void* offset = reinterpret_cast<const void*>(static_cast<std::uintptr_t>(firstIndex) * sizeof(GLuint));
    glDrawElementsInstancedBaseInstance(mode, indexCount, GL_UNSIGNED_INT, offset, instances, baseInstance);
}

void StateTracker::drawElementsIndirect(GLenum mode, GLuint commands, std::size_t offset) {
    if (mIndirect != commands) {
        glBindBuffer(GL_DRAW_INDIRECT_BUFFER, commands);
        mIndirect = commands;
    }
    glDrawElementsIndirect(mode, GL_UNSIGNED_INT, reinterpret_cast<const void*>(static_cast<std::uintptr_t>(offset)));
}

void StateTracker::bindStorageBuffer(int binding, GLuint buffer) {
    TESSERA_ASSERT(binding >= 0 && binding < static_cast<int>(mStorage.size()));
    GLuint& bound = mStorage[static_cast<std::size_t>(binding)];
    if (bound == buffer) return void(++mDropped);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, static_cast<GLuint>(binding), buffer);
    bound = buffer;
}
void StateTracker::drawArrays(GLenum mode, GLsizei vertexCount) { glDrawArrays(mode, 0, vertexCount); }
void StateTracker::dispatch(GLuint groupsX, GLuint groupsY, GLuint groupsZ) { glDispatchCompute(groupsX, groupsY, groupsZ); }
void StateTracker::memoryBarrier(GLbitfield barriers) { glMemoryBarrier(barriers); }

}  // namespace tessera::gl
