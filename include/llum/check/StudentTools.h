#pragma once

#include "llum/check/StudentProgram.h"
#include "llum/core/Image.h"
#include "llum/core/Scene.h"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace llum::io {
class Subprocess;
}

namespace llum::check {

/// How much the trace of one pixel of the "yours" view may compute (`llum explain --shaders` in
/// a process of its own: starting llum, a context, compiling, tracing; about 0.3 s of CPU time
/// for a course's pair): one that computes longer (a loop at that pixel) is killed and says so.
/// CPU time, not the clock's: on a machine loaded by other work a good trace takes seconds of
/// waiting, a loop burns its CPU time as fast as it gets it.
inline constexpr double TRACE_SECONDS = 3.0;
/// The same for a watched variable's image (`llum render --shaders --watch`).
inline constexpr double WATCH_SECONDS = 3.0;
/// Whatever it computed, a trace or a watch still running after this long is killed too (a
/// process that waits for something that never comes).
inline constexpr double TOOL_WALL_SECONDS = 20.0;

/// The scene's lights as the student's program must get them: an eye-space light (a model
/// alone is lit from the eye) converted to the world position and direction it has under the
/// scene's camera, so that the pair receives it in the space it expects (llum check binds a
/// light position as a world position, times view for a pair that wants SCO).
std::vector<Light> studentLights(const Scene& scene);

/// The scene as one view of the 3D area shows it to the student's program, while it lives:
/// that view's size, a shading (the reference's: a trace's scene file says it), and the lights
/// where the student's program gets them (studentLights); all restored after.
class StudentView {
  public:
    StudentView(Scene& s, int width, int height, Shading shading)
        : scene_(s), image_(s.image), shading_(s.shading), lights_(studentLights(s)) {
        s.image.width = std::max(1, width);
        s.image.height = std::max(1, height);
        s.shading = shading;
        std::swap(s.lights, lights_);
    }
    ~StudentView() {
        std::swap(scene_.lights, lights_);
        scene_.image = image_;
        scene_.shading = shading_;
    }
    StudentView(const StudentView&) = delete;
    StudentView& operator=(const StudentView&) = delete;

  private:
    Scene& scene_;
    ImageSettings image_;
    Shading shading_;
    std::vector<Light> lights_;
};

/// The --set arguments of `arguments` (what `llum view --shaders` was given after the pair):
/// the ones `llum explain` and `llum render` take. Sets `names` when --names was among them.
std::vector<std::string> traceArguments(const std::vector<std::string>& arguments, bool* names);

/// One llum command in a process of its own (io::Subprocess), its stdout and stderr into
/// files of `dir`, killed once it has used `cpuSeconds` of CPU time (all its threads: llvmpipe
/// draws in several) or run `wallSeconds`; polled, never waited for.
class ChildCommand {
  public:
    enum class State { Running, Done, Failed, TimedOut };
    ChildCommand(const std::vector<std::string>& argv, const std::filesystem::path& dir,
                 const std::string& name, double cpuSeconds, double wallSeconds);
    ~ChildCommand();
    ChildCommand(const ChildCommand&) = delete;
    ChildCommand& operator=(const ChildCommand&) = delete;

    /// Never blocks; past either limit the process (and its children) is killed: TimedOut.
    State poll();
    State state() const { return state_; }
    /// Its stdout, once Done.
    const std::string& output() const { return output_; }
    /// Failed: its stderr's last line, or the signal that ended it.
    const std::string& error() const { return error_; }
    double seconds() const; ///< its wall time so far
    /// The CPU time it used (user and system, all its threads), as of the last poll.
    double cpuSeconds() const { return cpu_; }

  private:
    std::filesystem::path out_, err_;
    std::unique_ptr<io::Subprocess> process_;
    double cpuLimit_, wallLimit_, cpu_ = 0.0;
    State state_ = State::Running;
    std::string output_, error_;
};

/// The trace of a pixel and the image of a watched variable, for the "yours" view: each a
/// llum command on copies of the pair drawing now and a scene file of the view (writeScene, at
/// the view's size, the lights as studentLights gives them), in a process of its own with a
/// deadline. The window never runs the student's program.
class StudentTools {
  public:
    /// `llum` is the binary (the viewer's own); `arguments` are `llum view`'s after the pair.
    StudentTools(std::filesystem::path llum, std::vector<std::string> arguments);
    ~StudentTools(); ///< stops what runs, removes its folder
    StudentTools(const StudentTools&) = delete;
    StudentTools& operator=(const StudentTools&) = delete;

    /// Starts `llum explain SCENE --pixel X,Y --shaders ...` on `scene` (its image size is the
    /// view's), stopping a trace that runs.
    void trace(const Scene& scene, const ShaderPair& pair, int x, int y);
    /// Starts `llum render SCENE --shaders ... --watch SPEC`, stopping a watch that runs.
    void watch(const Scene& scene, const ShaderPair& pair, const std::string& spec);
    void stopWatch() { watch_.reset(); }

    /// Once a frame: true when a trace or watch ended since the last poll.
    bool poll();
    bool tracing() const { return trace_ != nullptr; }
    bool watching() const { return watch_ != nullptr; }

    /// The last trace's text: the student's source with the values inline (as `llum explain
    /// --shaders` prints it, the temporary files' names replaced by the student's), or one
    /// line that says why there is none ("yours: the trace timed out ...").
    const std::string& traceText() const { return traceText_; }
    /// The last watch's image (none when it failed), and its note: llum render's line ("L
    /// (vec3), frag:47 at 12000 pixels") or why it failed.
    const std::optional<Image>& watchImage() const { return watchImage_; }
    const std::string& watchNote() const { return watchNote_; }
    /// Seconds the last trace and watch took, start to end, and the trace's CPU seconds.
    double traceSeconds() const { return traceSeconds_; }
    double traceCpuSeconds() const { return traceCpu_; }
    double watchSeconds() const { return watchSeconds_; }

  private:
    struct Files {
        std::filesystem::path scene, vertex, fragment;
    };
    Files write(const std::string& job, const Scene& scene, const ShaderPair& pair);

    std::filesystem::path llum_, dir_;
    std::vector<std::string> arguments_;
    bool names_ = false;
    std::unique_ptr<ChildCommand> trace_, watch_;
    ShaderPair tracePair_;
    Files traceFiles_;
    std::string traceText_, watchNote_;
    std::optional<Image> watchImage_;
    int watchWidth_ = 0; ///< the view's width the watch was asked for
    double traceSeconds_ = 0.0, traceCpu_ = 0.0, watchSeconds_ = 0.0;
};

} // namespace llum::check
