#pragma once

// Hashing shared by llum_core's algorithms (welding, the closed-surface test). Private to the
// library: not installed.
#include <cstdint>

namespace llum::detail {

/// MurmurHash3's 64-bit finaliser: every input bit reaches every output bit, the high bits
/// included (what a bucket index taken from them needs).
constexpr std::uint64_t mix64(std::uint64_t h) {
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ull;
    h ^= h >> 33;
    return h;
}

} // namespace llum::detail
