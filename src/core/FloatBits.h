#pragma once

// Private to src/core: a float's bit pattern. std::bit_cast would say it in one call, but
// emscripten's libc++ 13 (the web build, scripts/web.sh) has none; memcpy is what bit_cast
// compiles to, on both toolchains.

#include <cstdint>
#include <cstring>

namespace llum {

inline std::uint32_t floatBits(float f) {
    static_assert(sizeof(float) == sizeof(std::uint32_t));
    std::uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

} // namespace llum
