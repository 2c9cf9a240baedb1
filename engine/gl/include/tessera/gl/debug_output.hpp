#pragma once
// KHR_debug messages to the log. Counts messages of type error and undefined behaviour so tests and tools can
// fail on any of them.
#include <atomic>
#include <string>
#include <vector>

#include <glad/gl.h>

#include "tessera/core/log.hpp"

namespace tessera::gl {

class DebugOutput {
public:
    // Installs the callback on the current context (synchronous, so messages arrive inside the faulty call).
    explicit DebugOutput(const Logger& logger);
    ~DebugOutput();
    DebugOutput(const DebugOutput&) = delete;
    DebugOutput& operator=(const DebugOutput&) = delete;

    [[nodiscard]] int errorCount() const { return mErrors; }
    [[nodiscard]] const std::vector<std::string>& errors() const { return mErrorMessages; }
    void clearErrors();
    // Error-type messages from shader compilation are expected by tests that feed broken GLSL; those
    // tests raise this flag around the compile so only the unexpected ones count.
    void setExpectingCompileErrors(bool expecting) { mExpectingCompileErrors = expecting; }

private:
    static void GLAD_API_PTR callback(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                      const GLchar* message, const void* user);
    const Logger& mLogger;
    int mErrors = 0;
    bool mExpectingCompileErrors = false;
    std::vector<std::string> mErrorMessages;
};

}  // namespace tessera::gl
