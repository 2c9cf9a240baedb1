// The state tracker against a fake GL that gives a deleted name to the next object created, as NVIDIA's driver
// does (Mesa 22 never does, so no test on llvmpipe can see this). No context: glad's function pointers are
// pointed at the fake, which keeps the bindings GL itself would keep, including the unbinding GL does when a
// bound object is deleted. (Programs are not here: GL keeps a deleted current program's name taken until another
// is made current, which only the tracker itself does.)
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <set>
#include <string_view>

#include "tessera/gl/objects.hpp"
#include "tessera/gl/render_state.hpp"

namespace tessera::gl {
namespace {

// What the fake GL holds: live names per kind and every binding point the tracker sets.
struct FakeGl {
    std::map<std::string_view, std::set<GLuint>> live;  // by kind of object
    std::array<GLuint, StateTracker::kMaxTextureUnits> textureUnits{};
    std::array<GLuint, StateTracker::kMaxTextureUnits> samplerUnits{};
    std::array<GLuint, 8> imageUnits{};
    std::array<GLuint, StateTracker::kMaxUniformBindings> uniformBuffers{};
    std::array<GLuint, 8> storageBuffers{};
    GLuint indirectBuffer = 0, framebuffer = 0, vertexArray = 0;
    int calls = 0;  // binding calls that reached GL

    GLuint create(std::string_view kind) {
        auto& names = live[kind];
        GLuint name = 1;
        while (names.contains(name)) ++name;  // the lowest free name: a deleted one comes straight back
        names.insert(name);
        return name;
    }
    void destroy(std::string_view kind, GLuint name) { live[kind].erase(name); }
    void createMany(std::string_view kind, GLsizei n, GLuint* out) {
        for (GLsizei i = 0; i < n; ++i) out[i] = create(kind);
    }
    // A bind that reached GL.
    void bind(GLuint& point, GLuint name) {
        ++calls;
        point = name;
    }
    // GL 4.5 core, 5.1.2: a deleted object is unbound from every binding point of the current context.
    static void unbind(std::span<GLuint> points, GLuint name) { std::replace(points.begin(), points.end(), name, GLuint{0}); }
};

FakeGl* fake = nullptr;

void GLAD_API_PTR createBuffers(GLsizei n, GLuint* out) { fake->createMany("Buffer", n, out); }
void GLAD_API_PTR bufferStorage(GLuint, GLsizeiptr, const void*, GLbitfield) {}
void GLAD_API_PTR deleteBuffers(GLsizei n, const GLuint* names) {
    for (GLsizei i = 0; i < n; ++i) {
        FakeGl::unbind(fake->uniformBuffers, names[i]);
        FakeGl::unbind(fake->storageBuffers, names[i]);
        if (fake->indirectBuffer == names[i]) fake->indirectBuffer = 0;
        fake->destroy("Buffer", names[i]);
    }
}
void GLAD_API_PTR bindBufferRange(GLenum, GLuint index, GLuint buffer, GLintptr, GLsizeiptr) { fake->bind(fake->uniformBuffers.at(index), buffer); }
void GLAD_API_PTR bindBufferBase(GLenum, GLuint index, GLuint buffer) { fake->bind(fake->storageBuffers.at(index), buffer); }
void GLAD_API_PTR bindBuffer(GLenum, GLuint buffer) { fake->bind(fake->indirectBuffer, buffer); }
void GLAD_API_PTR drawElementsIndirect(GLenum, GLenum, const void*) {}

void GLAD_API_PTR createTextures(GLenum, GLsizei n, GLuint* out) { fake->createMany("Texture", n, out); }
void GLAD_API_PTR textureStorage2D(GLuint, GLsizei, GLenum, GLsizei, GLsizei) {}
void GLAD_API_PTR deleteTextures(GLsizei n, const GLuint* names) {
    for (GLsizei i = 0; i < n; ++i) {
        FakeGl::unbind(fake->textureUnits, names[i]);
        FakeGl::unbind(fake->imageUnits, names[i]);
        fake->destroy("Texture", names[i]);
    }
}
void GLAD_API_PTR bindTextureUnit(GLuint unit, GLuint texture) { fake->bind(fake->textureUnits.at(unit), texture); }
void GLAD_API_PTR bindImageTexture(GLuint unit, GLuint texture, GLint, GLboolean, GLint, GLenum, GLenum) { fake->bind(fake->imageUnits.at(unit), texture); }

void GLAD_API_PTR createSamplers(GLsizei n, GLuint* out) { fake->createMany("Sampler", n, out); }
void GLAD_API_PTR deleteSamplers(GLsizei n, const GLuint* names) {
    for (GLsizei i = 0; i < n; ++i) {
        FakeGl::unbind(fake->samplerUnits, names[i]);
        fake->destroy("Sampler", names[i]);
    }
}
void GLAD_API_PTR bindSampler(GLuint unit, GLuint sampler) { fake->bind(fake->samplerUnits.at(unit), sampler); }

void GLAD_API_PTR createFramebuffers(GLsizei n, GLuint* out) { fake->createMany("Framebuffer", n, out); }
void GLAD_API_PTR deleteFramebuffers(GLsizei n, const GLuint* names) {
    for (GLsizei i = 0; i < n; ++i) {
        if (fake->framebuffer == names[i]) fake->framebuffer = 0;  // reverts to the default framebuffer
        fake->destroy("Framebuffer", names[i]);
    }
}
void GLAD_API_PTR bindFramebuffer(GLenum, GLuint framebuffer) { fake->bind(fake->framebuffer, framebuffer); }

void GLAD_API_PTR createVertexArrays(GLsizei n, GLuint* out) { fake->createMany("VertexArray", n, out); }
void GLAD_API_PTR deleteVertexArrays(GLsizei n, const GLuint* names) {
    for (GLsizei i = 0; i < n; ++i) {
        if (fake->vertexArray == names[i]) fake->vertexArray = 0;
        fake->destroy("VertexArray", names[i]);
    }
}
void GLAD_API_PTR bindVertexArray(GLuint vertexArray) { fake->bind(fake->vertexArray, vertexArray); }

class StateTrackerNames : public ::testing::Test {
protected:
    void SetUp() override {
        fake = &mFake;
        glad_glCreateBuffers = createBuffers;
        glad_glNamedBufferStorage = bufferStorage;
        glad_glDeleteBuffers = deleteBuffers;
        glad_glBindBufferRange = bindBufferRange;
        glad_glBindBufferBase = bindBufferBase;
        glad_glBindBuffer = bindBuffer;
        glad_glDrawElementsIndirect = drawElementsIndirect;
        glad_glCreateTextures = createTextures;
        glad_glTextureStorage2D = textureStorage2D;
        glad_glDeleteTextures = deleteTextures;
        glad_glBindTextureUnit = bindTextureUnit;
        glad_glBindImageTexture = bindImageTexture;
        glad_glCreateSamplers = createSamplers;
        glad_glDeleteSamplers = deleteSamplers;
        glad_glBindSampler = bindSampler;
        glad_glCreateFramebuffers = createFramebuffers;
        glad_glDeleteFramebuffers = deleteFramebuffers;
        glad_glBindFramebuffer = bindFramebuffer;
        glad_glCreateVertexArrays = createVertexArrays;
        glad_glDeleteVertexArrays = deleteVertexArrays;
        glad_glBindVertexArray = bindVertexArray;
        glad_glObjectLabel = nullptr;  // labels are skipped without KHR_debug
    }
    void TearDown() override { fake = nullptr; }

    FakeGl mFake;
};

TEST_F(StateTrackerNames, ATextureMadeUnderADeletedTexturesNameIsReallyBound) {
    StateTracker state;
    auto first = std::make_optional<Texture>("", GL_TEXTURE_2D, GL_RGBA8, 4, 4);
    const GLuint name = first->id();
    state.bindTexture(3, name);
    ASSERT_EQ(mFake.textureUnits[3], name);
    first.reset();
    ASSERT_EQ(mFake.textureUnits[3], 0u) << "GL unbinds a deleted texture";
    const Texture second("", GL_TEXTURE_2D, GL_RGBA8, 4, 4);
    ASSERT_EQ(second.id(), name) << "the fake must hand the deleted name out again";
    state.bindTexture(3, second.id());
    EXPECT_EQ(mFake.textureUnits[3], second.id());
    // The cache still drops what is really redundant.
    const int calls = mFake.calls;
    state.bindTexture(3, second.id());
    EXPECT_EQ(mFake.calls, calls);
}

TEST_F(StateTrackerNames, AnImageUnitTakesATextureMadeUnderADeletedName) {
    StateTracker state;
    auto first = std::make_optional<Texture>("", GL_TEXTURE_2D, GL_RGBA16F, 4, 4);
    const GLuint name = first->id();
    state.bindImage(2, name, GL_WRITE_ONLY, GL_RGBA16F);
    first.reset();
    const Texture second("", GL_TEXTURE_2D, GL_RGBA16F, 4, 4);
    ASSERT_EQ(second.id(), name);
    state.bindImage(2, second.id(), GL_WRITE_ONLY, GL_RGBA16F);
    EXPECT_EQ(mFake.imageUnits[2], second.id());
}

TEST_F(StateTrackerNames, UniformStorageAndIndirectBuffersMadeUnderADeletedNameAreReallyBound) {
    StateTracker state;
    auto first = std::make_optional<Buffer>("", 256);
    const GLuint name = first->id();
    state.bindUniformBuffer(4, name, 0, 256);
    state.bindStorageBuffer(5, name);
    state.drawElementsIndirect(GL_TRIANGLES, name, 0);
    first.reset();
    ASSERT_EQ(mFake.uniformBuffers[4], 0u);
    ASSERT_EQ(mFake.storageBuffers[5], 0u);
    ASSERT_EQ(mFake.indirectBuffer, 0u);
    const Buffer second("", 256);
    ASSERT_EQ(second.id(), name);
    state.bindUniformBuffer(4, second.id(), 0, 256);
    state.bindStorageBuffer(5, second.id());
    state.drawElementsIndirect(GL_TRIANGLES, second.id(), 0);
    EXPECT_EQ(mFake.uniformBuffers[4], second.id());
    EXPECT_EQ(mFake.storageBuffers[5], second.id());
    EXPECT_EQ(mFake.indirectBuffer, second.id());
}

TEST_F(StateTrackerNames, ASamplerMadeUnderADeletedNameIsReallyBound) {
    StateTracker state;
    auto first = std::make_optional<Sampler>("");
    const GLuint name = first->id();
    state.bindSampler(7, name);
    first.reset();
    const Sampler second("");
    ASSERT_EQ(second.id(), name);
    state.bindSampler(7, second.id());
    EXPECT_EQ(mFake.samplerUnits[7], second.id());
}

TEST_F(StateTrackerNames, AFramebufferMadeUnderADeletedNameIsReallyBound) {
    StateTracker state;
    auto first = std::make_optional<Framebuffer>("");
    const GLuint name = first->id();
    state.bindFramebuffer(name);
    first.reset();
    ASSERT_EQ(mFake.framebuffer, 0u) << "GL falls back to the default framebuffer";
    const Framebuffer second("");
    ASSERT_EQ(second.id(), name);
    state.bindFramebuffer(second.id());
    EXPECT_EQ(mFake.framebuffer, second.id());
}

TEST_F(StateTrackerNames, AVertexArrayMadeUnderADeletedNameIsReallyBound) {
    StateTracker state;
    auto first = std::make_optional<VertexArray>("");
    const GLuint name = first->id();
    state.bindVertexArray(name);
    first.reset();
    const VertexArray second("");
    ASSERT_EQ(second.id(), name);
    state.bindVertexArray(second.id());
    EXPECT_EQ(mFake.vertexArray, second.id());
}

TEST_F(StateTrackerNames, EveryLiveTrackerForgetsAndADestroyedOneIsNotCalled) {
    auto first = std::make_optional<Texture>("", GL_TEXTURE_2D, GL_RGBA8, 4, 4);
    const GLuint name = first->id();
    StateTracker a;
    a.bindTexture(0, name);
    {
        StateTracker b;  // a second tracker (another context's) forgets too, then leaves the registry
        b.bindTexture(1, name);
    }
    first.reset();  // must not reach the destroyed tracker (AddressSanitizer would see it)
    const Texture second("", GL_TEXTURE_2D, GL_RGBA8, 4, 4);
    ASSERT_EQ(second.id(), name);
    a.bindTexture(0, second.id());
    EXPECT_EQ(mFake.textureUnits[0], second.id());
}

}  // namespace
}  // namespace tessera::gl
