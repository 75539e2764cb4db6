#pragma once

#include "llum/core/Image.h"

#include <filesystem>
#include <vector>

namespace llum {

/// Writes `frames` (all of one size) as an animated PNG (APNG: acTL, fcTL, fdAT chunks,
/// zlib from Debian's libz), looping, `delayMs` per frame. A viewer without APNG shows the
/// first frame. Written whole or not at all; throws IoError.
void writeApng(const std::vector<Image>& frames, const std::filesystem::path& path,
               int delayMs = 400);

} // namespace llum
