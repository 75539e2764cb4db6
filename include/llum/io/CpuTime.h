#pragma once

// The CPU time a process has used: what bounds the student's programs (a trial, a frame of the
// "yours" view, a trace, a watch) instead of the clock, so that a loaded machine, which makes a
// good program wait, does not make it time out, while a loop, which burns its CPU time as fast
// as it gets it, is still stopped.
namespace llum::io {

/// Seconds of CPU time (user and system, all its threads: llvmpipe draws in several) process
/// `pid` has used so far (/proc/PID/stat); 0 once it has gone.
double cpuSeconds(int pid);

} // namespace llum::io
