#pragma once

#include "BackgroundCheck.h"
#include "Script.h"
#include "StudentShaders.h"
#include "ViewerState.h"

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
              ViewerState& state);
    void reload() { shaders_.reload(); }
    /// A file dropped on the window: a .vert or .frag is one of the pair (the pair opens once
    /// both are known: dropped together, one after the other, or beside an open pair). False
    /// for any other file.
    bool drop(const std::filesystem::path& file, ViewerState& state);

    /// Once a frame before drawing: watches, tries, compiles, starts and polls the check; sets
    /// the reference side's shading to the stage llum check read in the program (once per
    /// version). In a scripted run every new status line (and error) is printed on stdout.
    void update(ViewerState& state, bool scripted);

    /// Replaces the scene by llum check's probe `id` (the split stays "yours | reference").
    /// Throws Error for an id that is no probe.
    static void showProbe(const std::string& id, ViewerState& state);

    /// The light llum check read back from the program drawing now, when it fixes one: the
    /// reference sides are lit by it instead of the scene's lights.
    const Light* referenceLight() const { return reference_ ? &*reference_ : nullptr; }

    check::StudentServer* server() const { return shaders_.server(); }
    bool active() const { return shaders_.active(); }

    /// A script's shaders, reload, wait-reload, check or probe line (the first four then wait).
    /// Throws Error when there is no pair to reload or check, or no such probe.
    void apply(const WindowAction& action, ViewerState& state);

    /// What a script line waits for: the pair settled (tried and compiled, or refused), one
    /// more change on disk settled, or the check of the program drawing now.
    enum class Wait { None, Settle, Change, Check };
    void startWait(Wait w);
    /// True while the script must wait; prints check's JSON on stdout when it is done.
    /// Throws Error when a wait runs past its time.
    bool waiting();

    /// The panel's "Your shaders" section.
    void drawPanel(ViewerState& state);

  private:
    void startCheck();
    void followStage(ViewerState& state, bool scripted);

    StudentShaders shaders_;
    BackgroundCheck check_;
    std::string printed_;
    std::string vertexPath_, fragmentPath_; // the panel's fields
    Wait wait_ = Wait::None;
    int waitFrom_ = 0;
    std::chrono::steady_clock::time_point waitStart_;
    int checkedGeneration_ = -1;
    std::optional<Light> reference_;
    int stageFollowed_ = 0; ///< the generation whose stage the reference side was set to
};

} // namespace llum::viewer
