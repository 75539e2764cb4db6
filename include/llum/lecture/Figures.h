#pragma once

#include <filesystem>
#include <vector>

namespace llum::lecture {

/// Renders the lecture's gallery into `folder` (created if missing): one PNG per idea, the
/// scene files, figures.json and index.html. `panelSize`: pixels per panel side. Returns
/// the figures' paths. Throws Error (GlError without a context, IoError).
std::vector<std::filesystem::path> writeFigures(const std::filesystem::path& folder,
                                                int panelSize = 224);

/// The bitmap font's scale for a gallery's labels: 2 (14-pixel lines) up to panels of 191
/// pixels, growing with them (4 at 512), so that `--size 512` labels stay readable.
inline constexpr int labelScaleFor(int panelSize) {
    return panelSize + 64 < 256 ? 2 : (panelSize + 64) / 128;
}

/// Subdivisions of the square in the "Discretitzar mes" figure.
inline constexpr int SUBDIVISIONS[] = {1, 2, 4, 8, 16, 32};

/// Light heights above the square's centre in the VS-limitation figure (the first is the
/// "how it should look / how it looks" pair) and in the approaching strip.
inline constexpr float LIMIT_HEIGHT = 0.5f;
/// The subdivision series' light: off the centre, so that no level's vertex sits right
/// under it (on the axis, the 2x2 square's centre vertex catches the whole highlight,
/// unclamped, and spreads it over four cells: worse than 1x1).
inline constexpr float SUBDIVISION_LIGHT[] = {0.3f, 0.2f, 0.5f};
inline constexpr float APPROACH_HEIGHTS[] = {2.0f, 1.0f, 0.5f, 0.25f, 0.1f};

/// The normals figure's close-up of the real model: its field of view divided by this.
inline constexpr float REAL_MODEL_ZOOM = 5.0f;

} // namespace llum::lecture
