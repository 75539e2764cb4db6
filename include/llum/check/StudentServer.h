#pragma once

// The student's program drawing every frame in a process of its own (`llum-student --serve`):
// the viewer's "yours" view, so that a loop only some camera or light position triggers, or a
// driver crash, costs that process and not the window.
#include "llum/check/StudentProgram.h"
#include "llum/core/Image.h"
#include "llum/core/Scene.h"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace llum::check {

/// `llum-student --serve`: makes a context in this process, builds the pair's StudentProgram,
/// then draws every request read from `in` and writes its image to `out` until `in` ends
/// (docs/viewer.md, "How it is built", gives the protocol). Returns the exit status: 0 when
/// `in` ended, 1 when the pair does not build (the error on stderr) or a message is malformed.
int serveHere(const ShaderPair& pair, const CheckOptions& options, int in, int out);

/// However little CPU time it used, a student's process that has not answered after this long
/// is stopped too (it waits for something that never comes).
inline constexpr double STUDENT_WALL_SECONDS = 30.0;

/// The caller's end of a `llum-student --serve` process: a scene sent, its image received, and
/// never a wait longer than the limit given. Once the process is gone (killed at a time-out,
/// crashed, exited) every later draw fails at once with the same error.
class StudentServer {
  public:
    /// Drawn as `options` say (their names, set values and light space). The texts are
    /// copied, so a file saved again meanwhile does not mix in. Throws Error when it cannot
    /// start. Ignores SIGPIPE in this process from then on: a write to a child that died must
    /// be an error here, not the end of the caller.
    StudentServer(const ShaderPair& pair, const CheckOptions& options);
    ~StudentServer(); ///< ends the process (closing its input; killed if it does not exit)
    StudentServer(const StudentServer&) = delete;
    StudentServer& operator=(const StudentServer&) = delete;

    /// Starts drawing `scene` at scene.image's size in the child (what StudentProgram::render
    /// reads of it: camera, lights, ambient, image, transforms, and the meshes when
    /// `geometryVersion` is 0 or differs from the last one sent). Never blocks: it writes what
    /// the pipe takes now (the child starts drawing), receive() the rest. False once failed().
    bool send(const Scene& scene, std::uint64_t geometryVersion);
    /// The image of the last send(), byte for byte what StudentProgram::render gives on a
    /// context of the same driver. Waits until the process has computed `seconds` of CPU time
    /// since the send (more for the first, by `setupSeconds`: the process starting and
    /// compiling), however long a loaded machine makes that take, and at most `wallSeconds` of
    /// the clock. None when it fails: the process is killed and error()
    /// says why ("timed out: ...", "the driver crashed (signal N)", its own error line).
    std::optional<Image> receive(double seconds, double setupSeconds,
                                 double wallSeconds = STUDENT_WALL_SECONDS);

    bool failed() const { return !error_.empty(); }
    const std::string& error() const { return error_; }
    /// The process id (tests kill it to see a crash reported).
    int pid() const;

  private:
    void fail(const std::string& why);
    void ended();     ///< the process closed its end: why, from its exit status and stderr
    bool writeSome(); ///< what the pipe takes now of the request; false once failed

    std::filesystem::path dir_;
    std::unique_ptr<io::Subprocess> process_;
    std::vector<char> outgoing_; ///< the request not yet written
    std::size_t written_ = 0;
    std::vector<char> incoming_; ///< the answer so far
    bool waiting_ = false, answeredOnce_ = false;
    std::uint64_t sentGeometry_ = 0;
    std::chrono::steady_clock::time_point sentAt_;
    double cpuAtSend_ = 0.0; ///< the process's CPU time when the request was sent
    std::string error_;
};

} // namespace llum::check
