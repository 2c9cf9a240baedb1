#include "tessera/gl/debug_output.hpp"

#include <string_view>

namespace tessera::gl {

DebugOutput::DebugOutput(const Logger& logger) : mLogger(logger) {
    if (!glDebugMessageCallback) {
        mLogger.warning("KHR_debug is not available: GL errors will not be reported");
        return;
    }
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(&DebugOutput::callback, this);
    // Notifications (buffer placement hints and the like) are noise at our scale.
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_NOTIFICATION, 0, nullptr, GL_FALSE);
}

DebugOutput::~DebugOutput() {
    if (glDebugMessageCallback) glDebugMessageCallback(nullptr, nullptr);
}

void DebugOutput::clearErrors() {
    mErrors = 0;
    mErrorMessages.clear();
}

void GLAD_API_PTR DebugOutput::callback(GLenum source, GLenum type, GLuint /*id*/, GLenum severity, GLsizei length,
                                        const GLchar* message, const void* user) {
    auto* self = static_cast<DebugOutput*>(const_cast<void*>(user));
    const std::string_view text(message, length >= 0 ? static_cast<std::size_t>(length) : std::string_view(message).size());
    // Undefined behaviour counts as an error: a frame drawn through it is not a frame to trust (NVIDIA reports a
    // depth texture sampled without comparison, or none bound, this way; the draw goes on and draws wrong).
    const bool isError = type == GL_DEBUG_TYPE_ERROR || type == GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR;
    const bool expected = isError && self->mExpectingCompileErrors && source == GL_DEBUG_SOURCE_SHADER_COMPILER;
    std::string line = "GL: ";
    line += text;
    if (isError && !expected) {
        ++self->mErrors;
        self->mErrorMessages.emplace_back(text);
        self->mLogger.error(line);
    } else if (severity == GL_DEBUG_SEVERITY_HIGH || severity == GL_DEBUG_SEVERITY_MEDIUM) {
        self->mLogger.warning(line);
    } else {
        self->mLogger.debug(line);
    }
}

}  // namespace tessera::gl
