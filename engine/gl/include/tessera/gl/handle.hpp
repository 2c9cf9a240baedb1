#pragma once
// The move-only ownership shared by every GL object wrapper: the id is deleted in the destructor if non-zero,
// moves zero the source, copies are deleted, release()/wrap() hand ids over to and from foreign code.
#include <cstdint>
#include <string_view>
#include <utility>

#include <glad/gl.h>

namespace tessera::gl {

// The kinds of object whose bindings the StateTracker caches by name (render_state.hpp); Other: none cached.
enum class ObjectKind : std::uint8_t { Buffer, VertexArray, Texture, Sampler, Framebuffer, Program, Other };

// Called by every wrapper just before it deletes its object: each live StateTracker drops whatever it cached for
// that name. GL may give a deleted name to the next object created (NVIDIA does at once; Mesa 22 does not), and a
// tracker still holding the old binding would skip binding the new object. Defined in render_state.cpp.
void forgetName(ObjectKind kind, GLuint name);

// Labels an object for RenderDoc/apitrace (glObjectLabel); no-op for an empty label.
void labelObject(GLenum identifier, GLuint id, std::string_view label);

template <typename Traits>
class Handle {
public:
    Handle() = default;
    ~Handle() { reset(); }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& other) noexcept : mId(std::exchange(other.mId, 0)) {}
    Handle& operator=(Handle&& other) noexcept {
        if (this != &other) {
            reset();
            mId = std::exchange(other.mId, 0);
        }
        return *this;
    }

    [[nodiscard]] GLuint id() const { return mId; }
    explicit operator bool() const { return mId != 0; }
    [[nodiscard]] GLuint release() { return std::exchange(mId, 0); }
    void reset() {
        if (mId != 0) {
            forgetName(Traits::kKind, mId);
            Traits::destroy(mId);
        }
        mId = 0;
    }
    void setLabel(std::string_view label) const { labelObject(Traits::kLabelIdentifier, mId, label); }

protected:
    explicit Handle(GLuint id) : mId(id) {}
    GLuint mId = 0;
};

}  // namespace tessera::gl
