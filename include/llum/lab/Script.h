#pragma once

// llum_lab: the lab's command language (docs/viewer.md): one table of commands and their forms,
// checked whole before anything runs, applied to the lab's Session. The scene's edits go through
// lab::edit (SceneEdits.h), so a script, the panel and the page refuse a value with the same
// words. What a line asks of the window (files, screenshots, frames, the pointer, the student's
// pair) comes back as an Action for the front end to do.
#include "llum/lab/Session.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace llum::lab {

/// One line of a viewer script: its number in the file and its words.
struct ScriptLine {
    int line = 0;
    std::vector<std::string> words;
};

/// A script of the viewer's commands (docs/viewer.md), checked whole before anything runs:
/// an unknown command or a malformed line throws ParseError "FILE:LINE: ...". Blank lines and
/// lines starting with # are skipped.
class Script {
  public:
    static Script parse(std::string_view text, const std::string& sourceName);
    static Script load(const std::filesystem::path& path);

    const std::vector<ScriptLine>& lines() const { return lines_; }
    const std::string& source() const { return source_; }
    /// "FILE:LINE: " for messages about a line.
    std::string where(const ScriptLine& l) const;
    void append(ScriptLine l) { lines_.push_back(std::move(l)); }

  private:
    std::string source_;
    std::vector<ScriptLine> lines_;
};

/// What a line asks of the window rather than of the state.
struct Action {
    enum Kind {
        None,
        Open,
        Save,
        Screenshot,
        WindowScreenshot,
        Wait,
        Benchmark,
        Quit,
        Mouse,
        Drop,
        Shaders,
        Reload,
        WaitReload,
        Check,
        Probe,
        Inspect,   ///< an inspection of a "yours" view: printed once its trace is done
        Inspector, ///< prints the inspector's text as it is now (once a trace running is done)
        Watch,     ///< `watch NAME[@LINE]` / `watch off` (the state's `watch` is set)
        PanelText, ///< writes every word the window drew this frame to `path` (tests, docs)
        Print      ///< `text` goes to stdout as it is (the inspector's text of a reference view)
    };
    Kind kind = None;
    std::string path; // Open, Save, Screenshot, WindowScreenshot, Drop, PanelText; Shaders: the
                      // vertex; Probe: its id
    int frames = 0;   // Wait, Benchmark
    // Mouse: the pointer at (x, y) of the 3D view with these buttons held, `scroll` steps.
    float x = 0.0f, y = 0.0f;
    bool left = false, middle = false, shift = false;
    double scroll = 0.0;
    std::string second; // Shaders: the fragment shader
    std::string text;   // Print
};

/// Applies one checked line to the state, or returns what the window must do. Throws Error
/// (without the line's position: the caller adds it) when the line does not fit the scene,
/// e.g. a light that does not exist.
Action apply(const ScriptLine& line, Session& state, int viewWidth, int viewHeight);

/// Every command with its arguments, one per line (for errors and the docs).
const std::vector<std::string>& scriptCommands();

} // namespace llum::lab
