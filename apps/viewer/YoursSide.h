#pragma once

#include "llum/check/BackgroundCheck.h"
#include "llum/check/StudentShaders.h"
#include "llum/check/StudentTools.h"
#include "llum/lab/Script.h"
#include "llum/lab/Session.h"

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace llum::viewer {

struct ViewerOptions;

/// The window's "yours" side: the student's pair (StudentShaders), llum check rerun in the
/// background after every good reload (BackgroundCheck), what the panel shows of both and
/// what a script waits for.
class YoursSide {
  public:
    explicit YoursSide(const ViewerOptions& options);

    /// Opens a pair; with no side showing "yours" yet, the split becomes "yours | phong" with
    /// the heat map.
    void open(const std::filesystem::path& vertex, const std::filesystem::path& fragment,
              lab::Session& state);
    void reload() { shaders_.reload(); }
    /// A file dropped on the window: a .vert or .frag is one of the pair (the pair opens once
    /// both are known: dropped together, one after the other, or beside an open pair). False
    /// for any other file.
    bool drop(const std::filesystem::path& file, lab::Session& state);

    /// Once a frame before drawing: watches, tries, compiles, starts and polls the check; sets
    /// the reference side's shading to the stage llum check read in the program (once per
    /// version); starts the trace of a new inspection of a "yours" view and the image of a
    /// watched variable when what it shows changed (at once in a scripted run, else once the
    /// state has held still a moment: a drag does not start a process a frame), and takes
    /// what they give. In a scripted run every new status line (and error) is printed on
    /// stdout. `viewWidth` x `viewHeight` is the 3D area.
    void update(lab::Session& state, bool scripted, int viewWidth, int viewHeight);

    /// What the yours sides show instead of the program's image while a variable is watched
    /// (the last watch image, or an empty image until there is one); null otherwise.
    const Image* watchImage(const lab::Session& state) const;

    /// Replaces the scene by llum check's probe `id` (the split stays "yours | reference").
    /// Throws Error for an id that is no probe.
    static void showProbe(const std::string& id, lab::Session& state);

    /// The light llum check read back from the program drawing now, when it fixes one: the
    /// reference sides are lit by it instead of the scene's lights.
    const Light* referenceLight() const { return reference_ ? &*reference_ : nullptr; }

    check::StudentServer* server() const { return shaders_.server(); }
    bool active() const { return shaders_.active(); }

    /// A script's shaders, reload, wait-reload, check, probe, inspect (of a yours view),
    /// inspector or watch line (all but probe then wait). Throws Error when there is no pair to
    /// reload, check or watch, or no such probe.
    void apply(const lab::Action& action, lab::Session& state);

    /// What a script line waits for: the pair settled (tried and compiled, or refused), one
    /// more change on disk settled, the check of the program drawing now, the trace of the
    /// inspected pixel, or the image of the watched variable.
    enum class Wait { None, Settle, Change, Check, Trace, Watch };
    void startWait(Wait w);
    /// True while the script must wait; prints check's JSON, the inspector's text (the trace,
    /// then the reference's explanation) or the watch's note on stdout when it is done.
    /// Throws Error when a wait runs past its time.
    bool waiting(const lab::Session& state);

    /// The panel's "Your shaders" section.
    void drawPanel(lab::Session& state);

  private:
    void startCheck();
    void followStage(lab::Session& state, bool scripted);
    void updateTrace(lab::Session& state, bool scripted);
    void updateWatch(lab::Session& state, bool scripted, int viewWidth, int viewHeight);

    check::StudentShaders shaders_;
    check::BackgroundCheck check_;
    std::string printed_;
    std::string vertexPath_, fragmentPath_; // the panel's fields
    Wait wait_ = Wait::None;
    int waitFrom_ = 0;
    std::chrono::steady_clock::time_point waitStart_;
    int checkedGeneration_ = -1;
    std::optional<Light> reference_;
    int stageFollowed_ = 0; ///< the generation whose stage the reference side was set to

    check::StudentTools tools_;
    using Clock = std::chrono::steady_clock;
    int inspectionSeen_ = -1, inspectionTraced_ = -1;
    Clock::time_point inspectionSince_;
    std::string watchWanted_, watchStarted_, watchField_ = "L";
    Clock::time_point watchSince_;
};

} // namespace llum::viewer
