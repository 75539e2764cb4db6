#pragma once

// The words the viewer's window draws over its views, made from the session: the corner's line,
// what `panel-text` adds after the panel's own words, a `benchmark` line, a vocabulary name as
// shown, the name of key P's next screenshot. GL-free: the window only draws them.
#include "llum/core/Messages.h"
#include "llum/lab/Session.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace llum::lab {

/// A vocabulary name as shown ("eye" -> "ull (SCO)"): the catalogue's `name.NAME` where it
/// has one (gouraud, phong, flat are the lecture's names in every language).
std::string shownName(Language language, std::string_view name);

/// The view's top-left line: frames per second (once `fps` > 0: nothing is measured in the
/// first half second), the triangles and the shading, in the session's language.
std::string cornerText(const Session& s, float fps);

/// What `panel-text` writes after the words the panel drew (which carry no views' labels nor
/// the corner): each view's label of a split, one a line, then the corner's line. Starts and
/// ends with a newline.
std::string panelTextTail(const Session& s, float fps);

/// A script's `benchmark N`: `frames` frames of `width` x `height` in `seconds`, of which
/// `yoursSeconds` on the "yours" sides (0: none drawn), one line with its newline.
std::string benchmarkLine(const Session& s, int frames, int width, int height, double seconds,
                          double yoursSeconds);

/// Frames per second over each half second: count() once a frame at `now` (seconds on the
/// clock `start` was read on); fps is 0 until the first half second has passed.
struct FrameRate {
    explicit FrameRate(double startSeconds) : start(startSeconds) {}
    double start;
    int frames = 0;
    float fps = 0.0f;
    void count(double now);
};

/// The keys H shows: each key's name (the catalogue's where it is a word: "left drag") and
/// what it does, in `language`.
std::vector<std::pair<std::string, std::string>> keyHelp(Language language);

/// A light's heading in the panel: "light 0 (directional) [eye (SCO)]", in `language`.
std::string lightTitle(std::size_t index, const Light& light, Language language);

/// "0: sphere", "1: bunny.obj": each object of the scene as the panel's list names it.
std::vector<std::string> objectNames(const Scene& scene);

/// Key P's file: llum-view-001.png, -002, ..., the first not taken in `dir` (the current
/// folder by default, the name then alone).
std::string freeScreenshotName(const std::filesystem::path& dir = {});

} // namespace llum::lab
