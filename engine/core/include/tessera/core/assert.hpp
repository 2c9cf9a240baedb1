#pragma once
// Programmer mistakes only: prints the function and the broken condition, then aborts.
namespace tessera::detail {
[[noreturn]] void assertFailed(const char* condition, const char* function, const char* file, int line);
}

#define TESSERA_ASSERT(condition)                                                               \
    do {                                                                                        \
        if (!(condition)) ::tessera::detail::assertFailed(#condition, __func__, __FILE__, __LINE__); \
    } while (false)
