#pragma once

// A batch's submissions are checked in `llum-student --check` processes (StudentMain.cpp), one
// per thread of the batch, each started with posix_spawn: the probes' GL children are then
// forked by a process that runs one thread, never by the batch's threads (a fork() beside a
// thread that may hold the allocator's lock can hang the child).
//
// The protocol, on the worker's stdin and stdout (both ends are this binary on this machine:
// the numbers go in its own byte order; a string is a u64 length and its bytes):
//
//   caller -> worker, a request per submission: string vertex, fragment, outDir,
//     exercise file, the options as JSON (studentOptionsJson), f64 budget seconds
//   worker -> caller, its answer: u32 kind (Answer::Kind), string message, string report
//     (formatJson's text, for Report)
#include "llum/check/Check.h"
#include "llum/io/Subprocess.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace llum::check {

class TempDir;

/// `llum-student --check`: answers every request read from `in` on `out` until `in` ends.
/// Returns the exit status: 0 when `in` ended, 1 when a request is malformed.
int serveChecks(int in, int out);

/// The caller's end of one `llum-student --check` process, started at the first check and
/// again after one ended early. Its temporary folders are in one of the caller's own
/// (TMPDIR there), removed with it: a worker killed at an interruption leaves nothing.
class CheckWorker {
  public:
    struct Answer {
        /// Report: `report` holds formatJson's text; Budget, Io, Error: what checkShaders
        /// threw (BudgetExceeded, IoError, another std::exception), `message` its text;
        /// Unknown: something else was thrown; Ended: the process ended without an answer
        /// (`message` says how).
        enum Kind : std::uint32_t { Report, Budget, Io, Error, Unknown, Ended } kind = Ended;
        std::string message;
        std::string report;
    };
    CheckWorker();
    ~CheckWorker();
    CheckWorker(const CheckWorker&) = delete;
    CheckWorker& operator=(const CheckWorker&) = delete;

    /// checkShaders(vertex, fragment, options) under a Budget of `budgetSeconds`, in the
    /// worker. Throws Interrupted (the worker killed) when this process is interrupted
    /// meanwhile, Error when no worker can be started.
    Answer check(const std::filesystem::path& vertex, const std::filesystem::path& fragment,
                 const CheckOptions& options, double budgetSeconds);

    /// The worker's process id, -1 before the first check (tests kill it).
    int pid() const { return process_ ? process_->pid() : -1; }

  private:
    Answer ended();

    std::unique_ptr<TempDir> temp_;
    std::unique_ptr<io::Subprocess> process_; ///< destroyed (killed) before temp_ goes
};

} // namespace llum::check
