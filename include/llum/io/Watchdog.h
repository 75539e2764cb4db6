#pragma once

// A wall-clock bound on work that cannot be interrupted from inside: a draw of the student's
// program runs in the driver until it ends, and a loop that does not end (llvmpipe stops one
// only after some 65,000 turns per fragment) can keep `llum explain` or `llum render` busy
// for minutes. When the bound passes, the process says what took too long on stderr and
// exits with status 1 at once; nothing was written yet (the commands write their output
// only at the end, a PNG through a temporary file), so nothing is left half-written.
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace llum::io {

class Watchdog {
  public:
    /// `seconds` <= 0: no bound. `what`: the work, for the message ("the trace of your
    /// shaders at pixel 385,420").
    Watchdog(double seconds, std::string what);
    ~Watchdog(); ///< the work ended in time: the bound is lifted
    Watchdog(const Watchdog&) = delete;
    Watchdog& operator=(const Watchdog&) = delete;

    /// The message printed when the bound passes (without "llum: error: ").
    static std::string message(double seconds, const std::string& what);

  private:
    std::mutex mutex_;
    std::condition_variable done_;
    bool finished_ = false;
    std::thread thread_;
};

} // namespace llum::io
