#include "llum/core/Assert.h"

#include <cstdio>
#include <cstdlib>

namespace llum::detail {

void assertFailed(const char* condition, const char* message, const char* file, int line) {
    std::fprintf(stderr, "llum: internal error: %s (%s) at %s:%d\n", message, condition, file,
                 line);
    std::abort();
}

} // namespace llum::detail
