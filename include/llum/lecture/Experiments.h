#pragma once

#include "llum/core/Scene.h"

#include <filesystem>
#include <optional>
#include <string>

namespace llum::lecture {

/// What `llum experiment vs-or-fs` finds for one shading mode: the centre pixel of a large
/// two-triangle square against the pixels at its four vertices, as a light comes close.
struct VsOrFsResult {
    Shading shading;
    bool perFragment = false; ///< the verdict
    std::string report;       ///< the measurements, one line per light height
    std::string answer;       ///< what they mean, in sentences
};

/// Runs llum's own renderer in `shading` (gouraud or phong...) and decides from pixels alone
/// whether it lights per vertex or per fragment. Writes vs-or-fs-MODE.png into `folder`.
VsOrFsResult vsOrFs(Shading shading, const std::filesystem::path& folder);

/// The mode smoothing.png is lit in, and its title, which says so.
inline constexpr Shading SMOOTHING_SHADING = Shading::Phong;
inline constexpr const char* SMOOTHING_TITLE =
    "Face vs vertex normals, lit per fragment (phong): faceted and curved";

/// `llum experiment smoothing`: face vs vertex normals on a faceted model (cube) and a curved
/// one (sphere), lit per fragment; returns the answer text and writes smoothing.png.
std::string smoothing(const std::filesystem::path& folder);

/// `llum experiment cost`: the quick cost sweep; returns the answer text and writes
/// cost.csv, cost.svg and cost.png.
std::string cost(const std::filesystem::path& folder, bool full);

} // namespace llum::lecture
