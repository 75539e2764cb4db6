#pragma once

namespace llum {
inline constexpr const char* VERSION = "0.1.0";
}
