#pragma once

#include <filesystem>
#include <optional>

namespace llum::viewer {

struct ViewerOptions {
    std::optional<std::filesystem::path> input;  ///< scene or model; the default scene if none
    std::optional<int> width, height;            ///< the 3D view's exact size (not resizable)
    std::optional<std::filesystem::path> script; ///< commands run one per frame
    int benchmarkFrames = 0;                     ///< > 0: time this many frames, print, quit
};

/// Opens the window and runs until it is closed or the script quits; returns the exit
/// status. Throws Error when there is no display (one line that suggests `llum render`),
/// when the script is malformed (before the window opens) or a script line fails.
int runViewer(const ViewerOptions& options);

} // namespace llum::viewer
