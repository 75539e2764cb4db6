#pragma once

#include "llum/check/Check.h"
#include "llum/check/StudentProgram.h"
#include "llum/check/StudentServer.h"

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace llum::check {

/// The limit on a version's trial render (docs/viewer.md), in CPU time (a loaded machine makes
/// a good trial wait, not compute): one that draws nothing within it is "timed out" and never
/// draws in the window. It includes starting llum and a context.
inline constexpr double TRIAL_SECONDS = 2.0;
/// How much CPU time the program's own process may spend on a frame of the "yours" view: one
/// that has not answered by then is "timed out", the process killed, the last image kept. The
/// first frame of a process may take TRIAL_SECONDS more (starting llum, a context, compiling).
/// Either waits STUDENT_WALL_SECONDS of the clock at most (StudentServer.h).
inline constexpr double FRAME_SECONDS = 2.0;

/// How long both files' sizes and times stay the same before a change on disk is judged: an
/// editor's save (truncate, then write; or write a new file and rename it) is seen whole, not
/// half-written. An empty file waits EMPTY_SAVE_SETTLE_SECONDS: an editor may pause between the
/// truncation and the writing. Until then the last good program keeps drawing.
inline constexpr double SAVE_SETTLE_SECONDS = 0.15;
inline constexpr double EMPTY_SAVE_SETTLE_SECONDS = 1.0;

/// The student's pair behind the "yours" view: the files watched; each new version compiled
/// on the window's context (errors at once), drawn once in a process of its own (llum check's
/// TrialRender) and only then drawn every frame, in another process of its own
/// (StudentServer: the window never runs the student's program). The last good
/// program keeps drawing through any error in a newer version; once its own process times
/// out or crashes, its last image stays until the next save or reload.
class StudentShaders {
  public:
    /// `llum` runs the trials (`llum check --trial`), with `arguments` (--names, --set).
    StudentShaders(CheckOptions options, std::filesystem::path llum,
                   std::vector<std::string> arguments);
    ~StudentShaders();

    /// Watches this pair from now on; the next update tries it.
    void open(const std::filesystem::path& vertex, const std::filesystem::path& fragment);
    /// Tries the pair again at the next update, changed or not.
    void reload();

    /// Once a frame, between frames: notices a change on disk (the files' times and sizes),
    /// waits for it to settle (SAVE_SETTLE_SECONDS with no further change), compiles the new
    /// version on the current context and starts its trial; once the trial has drawn, the new
    /// version's process draws. A process that timed out or crashed in the last frame is let go,
    /// its error the status.
    void update();

    bool active() const { return !vertex_.empty(); }
    /// Nothing waiting: no change unread or settling, no trial running.
    bool settled() const { return !pending_ && !settling_ && !trial_; }
    /// What draws the "yours" view; none before the first good version and after its process
    /// failed.
    StudentServer* server() const { return server_.get(); }
    /// What went wrong with the newest version (a compile error with its source lines, a bad
    /// file, a time-out); empty once a version draws.
    const std::string& error() const { return error_; }
    /// One line for the panel and a script's stdout: what the last try gave.
    const std::string& status() const { return status_; }
    /// Versions that compiled and drew so far; one more on every good reload.
    int generation() const { return generation_; }
    /// Changes on disk seen so far (a script's `wait-reload` waits for one more).
    int changesSeen() const { return changes_; }
    /// From the file's change on disk to the new program drawing, for the last good reload
    /// that came from a change.
    std::optional<double> lastLatency() const { return latency_; }
    /// "a.vert + b.frag": the files of the program drawing now (empty before the first).
    const std::string& drawnNames() const { return drawnNames_; }
    /// The texts of the program drawing now (or that drew last, when its process failed): what
    /// a trace or a watch runs.
    const ShaderPair& drawnPair() const { return drawnPair_; }
    const std::filesystem::path& vertexFile() const { return vertex_; }
    const std::filesystem::path& fragmentFile() const { return fragment_; }
    const CheckOptions& options() const { return options_; }

  private:
    struct Stamp {
        bool exists = false;
        std::filesystem::file_time_type time{};
        std::uintmax_t size = 0;
        bool operator==(const Stamp&) const = default;
    };
    static Stamp stamp(const std::filesystem::path& p);
    void fail(const std::string& error, const std::string& line);

    CheckOptions options_;
    std::filesystem::path llum_;
    std::vector<std::string> arguments_;
    std::filesystem::path vertex_, fragment_;
    Stamp vertexStamp_, fragmentStamp_;
    bool pending_ = false, fromChange_ = false, settling_ = false;
    std::chrono::steady_clock::time_point lastChange_{}; ///< when a stamp last moved
    std::filesystem::file_time_type changedAt_{};
    std::unique_ptr<StudentProgram> candidate_; ///< compiled, its trial running
    ShaderPair candidatePair_, drawnPair_;
    std::unique_ptr<TrialRender> trial_;
    std::unique_ptr<StudentServer> server_;
    std::string error_, status_, drawnNames_;
    int generation_ = 0, changes_ = 0;
    std::optional<double> latency_;
};

} // namespace llum::check
