#pragma once
// The lab's "yours" side without a window: the student's pair (StudentShaders), llum check
// rerun in the background after every good reload (BackgroundCheck), the trace and the watch
// (StudentTools), what a script waits for, and what the panel says of them in the student's
// language. The viewer draws it (apps/viewer/YoursSide.cpp); the decisions are here.
#include "llum/check/BackgroundCheck.h"
#include "llum/check/StudentShaders.h"
#include "llum/check/StudentTools.h"
#include "llum/core/Messages.h"
#include "llum/lab/Script.h"
#include "llum/lab/Session.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace llum::check {

/// What the panel says of the last finished check: `result` on a line of its own (the verdict,
/// its seconds, "older" when it is not of the program drawing now), then each of `lines`
/// wrapped: the check's error, each finding (the mistake's sentence in the student's language
/// where the catalogue has one, else the diagnosis's English text), the light the program
/// fixes and the stage it lights in.
struct CheckLines {
    std::string result;
    std::vector<std::string> lines;
};

/// The facts CheckLines is made of (BackgroundCheck's, or a test's own).
struct CheckFacts {
    std::string verdict, error, stage;
    double seconds = 0.0;
    bool older = false; ///< of a version before the one drawing now
    std::vector<CheckFinding> findings;
    const Light* fixedLight = nullptr; ///< the light the reference sides are lit by
};
CheckLines checkLines(const CheckFacts& facts, Language language);

class StudentSide {
  public:
    /// `llum` runs the trials, the check, the trace and the watch with `arguments` (--names,
    /// --set as given to `llum view`); a scripted run's lines go to `out`.
    StudentSide(CheckOptions options, const std::filesystem::path& llum,
                const std::vector<std::string>& arguments, std::FILE* out = stdout);

    /// Opens a pair; with no side showing "yours" yet, the split becomes "yours | phong" with
    /// the heat map.
    void open(const std::filesystem::path& vertex, const std::filesystem::path& fragment,
              lab::Session& state);
    void reload() { shaders_.reload(); }
    /// A file dropped on the window: a .vert or .frag is one of the pair (the pair opens once
    /// both are known: dropped together, one after the other, or beside an open pair). False
    /// for any other file.
    bool drop(const std::filesystem::path& file, lab::Session& state);
    /// The panel's fields: the pair's files as typed or dropped.
    std::string vertexPath, fragmentPath;

    /// Once a frame before drawing: watches, tries, compiles, starts and polls the check; sets
    /// the reference side's shading to the stage llum check read in the program (once per
    /// version); starts the trace of a new inspection of a "yours" view and the image of a
    /// watched variable when what it shows changed (at once in a scripted run, else once the
    /// state has held still a moment: a drag does not start a process a frame), and takes
    /// what they give. In a scripted run every new status line (and error) goes to `out`.
    /// `viewWidth` x `viewHeight` is the 3D area.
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

    StudentServer* server() const { return shaders_.server(); }
    bool active() const { return shaders_.active(); }
    const StudentShaders& shaders() const { return shaders_; }
    const BackgroundCheck& check() const { return check_; }
    const StudentTools& tools() const { return tools_; }
    /// A check runs, or the program drawing now has none finished yet.
    bool checkRunning() const {
        return check_.running() || (shaders_.generation() > 0 && check_.generation() < 0);
    }
    /// The last finished check as the panel says it.
    CheckLines checkLines(const lab::Session& state) const;

    /// A script's shaders, reload, wait-reload, check, probe, inspect (of a yours view),
    /// inspector or watch line (all but probe then wait). Throws Error when there is no pair to
    /// reload, check or watch, or no such probe.
    void apply(const lab::Action& action, lab::Session& state);

    /// What a script line waits for: the pair settled (tried and compiled, or refused), one
    /// more change on disk settled, the check of the program drawing now, the trace of the
    /// inspected pixel, or the image of the watched variable.
    enum class Wait { None, Settle, Change, Check, Trace, Watch };
    void startWait(Wait w);
    /// True while the script must wait; writes check's JSON, the inspector's text (the trace,
    /// then the reference's explanation) or the watch's note to `out` when it is done.
    /// Throws Error when a wait runs past its time.
    bool waiting(const lab::Session& state);

  private:
    using Clock = std::chrono::steady_clock;
    void startCheck();
    void followStage(lab::Session& state, bool scripted);
    void updateTrace(lab::Session& state, bool scripted);
    void updateWatch(lab::Session& state, bool scripted, int viewWidth, int viewHeight);
    void print(const std::string& line) const;

    StudentShaders shaders_;
    BackgroundCheck check_;
    StudentTools tools_;
    std::FILE* out_;
    std::string printed_;
    Wait wait_ = Wait::None;
    int waitFrom_ = 0;
    Clock::time_point waitStart_;
    int checkedGeneration_ = -1;
    std::optional<Light> reference_;
    int stageFollowed_ = 0; ///< the generation whose stage the reference side was set to
    int inspectionSeen_ = -1, inspectionTraced_ = -1;
    Clock::time_point inspectionSince_;
    std::string watchWanted_, watchStarted_;
    Clock::time_point watchSince_;
};

} // namespace llum::check
