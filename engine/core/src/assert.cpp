#include "tessera/core/assert.hpp"

#include <cstdio>
#include <cstdlib>

namespace tessera::detail {

void assertFailed(const char* condition, const char* function, const char* file, int line) {
    std::fprintf(stderr, "%s:%d: %s: assertion failed: %s\n", file, line, function, condition);
    std::fflush(stderr);
    std::abort();
}

}  // namespace tessera::detail
