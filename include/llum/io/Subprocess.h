#pragma once

// A program in a process of its own: llum's helpers (`llum-import`, `llum-student`) and the
// viewer's llum commands. Started with posix_spawn, never a fork() of the caller: llum starts
// them while other threads run (OpenGL's, a batch's), and a forked copy of such a process
// inherits whatever lock another thread held at that instant; an exec'd program starts with
// nothing held.
#include "llum/core/Error.h"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace llum::io {

/// llum's helper program `name` (llum-import, llum-student): the environment variable `env`
/// when set (used as given: a wrong path is an error that names it); else beside the running
/// program (llum's build folder), or in libexec/llum/ beside an installed bin/; else
/// `installed` (where `cmake --install` puts it); else `built` (this build's own). Empty when
/// none is there.
std::filesystem::path helperProgram(const std::string& name, const char* env,
                                    const std::filesystem::path& installed,
                                    const std::filesystem::path& built);

/// A program that could not be started: "cannot run PROGRAM: why".
class SpawnError : public Error {
  public:
    SpawnError(const std::string& program, int error);
    int error() const { return error_; } ///< the errno posix_spawn gave

  private:
    int error_;
};

/// How a process ended.
struct ExitStatus {
    int code = -1;       ///< its exit status, -1 when a signal ended it
    int signal = 0;      ///< the signal that ended it, 0 when it exited
    bool killed = false; ///< by kill() (or a deadline of readAll)
    /// The exit status, or 128 + N for signal N (as a shell says it).
    int status() const { return signal != 0 ? 128 + signal : code; }
};

class Subprocess {
  public:
    /// What a standard stream is: /dev/null, a pipe to or from the caller, a file.
    enum class Stream { Null, Pipe, File };
    struct Spec {
        std::vector<std::string> argv; ///< argv[0] is the program's path
        Stream in = Stream::Null;
        Stream out = Stream::Null;
        std::filesystem::path outFile; ///< out == File: truncated, mode 0600
        std::filesystem::path errFile; ///< its stderr (truncated, 0600); empty: /dev/null
        /// A process group of its own: kill() ends its children too, and the terminal's Ctrl-C
        /// reaches the caller alone (which then decides).
        bool ownGroup = true;
        int niceness = 0;         ///< run this much below the caller's priority, children included
        int pipeBytes = 0;        ///< a pipe size to ask for (F_SETPIPE_SZ), 0: the default
        bool nonBlocking = false; ///< the caller's ends of the pipes O_NONBLOCK
    };

    /// Starts it; throws SpawnError when it cannot (IoError when no pipe can be made).
    explicit Subprocess(const Spec& spec);
    ~Subprocess(); ///< closes the pipes; kills it (and its group) while it runs
    Subprocess(const Subprocess&) = delete;
    Subprocess& operator=(const Subprocess&) = delete;

    int pid() const { return pid_; }
    int in() const { return in_; }   ///< the pipe to its stdin, -1 when none (or closed)
    int out() const { return out_; } ///< the pipe from its stdout, -1 when none (or closed)
    void closeIn();
    void closeOut();

    /// Everything it writes on stdout until it closes it, then waits for it to end; nullopt
    /// when `seconds` pass first (it is then killed). Needs out == Pipe.
    std::optional<std::string> readAll(double seconds);
    /// Never blocks: how it ended, once it has.
    std::optional<ExitStatus> poll();
    /// Blocks until it ends.
    ExitStatus wait();
    /// SIGKILL to it (and its group), then reaped. Nothing when it has ended.
    void kill();
    double seconds() const; ///< since it started

  private:
    void reaped(int status);

    int pid_ = -1;
    int in_ = -1, out_ = -1;
    std::optional<ExitStatus> exit_;
    bool ownGroup_ = true;
    std::chrono::steady_clock::time_point start_;
};

/// Reads exactly `n` bytes from the descriptor (a child's pipe), again after a signal and a
/// short read; false at the end of the input or on an error. `waiting`, when given, is asked
/// every 100 ms while a read would block (the caller's interruption: it may throw).
bool readExact(int fd, void* data, std::size_t n, void (*waiting)() = nullptr);

} // namespace llum::io
