#pragma once

// Programmer misuse (calling readback() with nothing drawn, ...) stops the program with the
// broken rule, in every build type; llum::Error (Error.h) is for what a user can cause.

namespace llum::detail {
[[noreturn]] void assertFailed(const char* condition, const char* message, const char* file,
                               int line);
} // namespace llum::detail

#define LLUM_ASSERT(condition, message)                                                            \
    ((condition) ? void(0) : ::llum::detail::assertFailed(#condition, message, __FILE__, __LINE__))
