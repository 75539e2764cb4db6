#pragma once

#include "llum/check/Check.h"
#include "llum/core/Messages.h"
#include "llum/scene/SceneLoader.h"

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace llum::viewer {

struct ViewerOptions {
    std::optional<std::filesystem::path> input;  ///< scene or model; the default scene if none
    LoadOptions load;                            ///< --view and --up for the input
    std::optional<int> width, height;            ///< the 3D view's exact size (not resizable)
    std::optional<std::filesystem::path> script; ///< commands run one per frame
    Language language = Language::English;       ///< --lang: the panel's and labels' words
    int benchmarkFrames = 0;                     ///< > 0: time this many frames, print, quit
    /// --shaders: the student's pair, drawn in the "yours" view (split with the reference).
    std::optional<std::pair<std::filesystem::path, std::filesystem::path>> shaders;
    check::CheckOptions checkOptions;              ///< --names and --set, parsed
    std::vector<std::string> checkArguments;       ///< the same as given, for the background check
    std::filesystem::path self = "/proc/self/exe"; ///< the llum binary that runs `llum check`
};

/// Opens the window and runs until it is closed or the script quits; returns the exit
/// status. Throws Error when there is no display (one line that suggests `llum render`),
/// when the script is malformed (before the window opens) or a script line fails.
int runViewer(const ViewerOptions& options);

} // namespace llum::viewer
