#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace llum::io {

/// What a long command is doing, on stderr, when stderr is a terminal and not `--quiet`
/// (SPEC §4): one line rewritten in place ("llum: drawing..."), cleared when done. Nothing at
/// all otherwise, so that logs and pipes see only errors and notes.
class Progress {
  public:
    explicit Progress(bool quiet);
    /// On or off whatever `out` is (a test's file).
    Progress(std::FILE* out, bool on) : on_(on), out_(out) {}
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    /// A new stage: "loading", "drawing", "writing", ...
    void stage(const std::string& what);
    /// A count within the stage ("frame 3/30"); shown at most ten times a second.
    void count(const std::string& what, int done, int total);
    /// Clears the line (before a note or an error is printed, and at the end).
    void clear();

  private:
    void show(const std::string& line);
    bool on_ = false;
    std::FILE* out_ = stderr;
    std::size_t shown_ = 0; ///< characters on the line now
    std::string stage_;
    std::chrono::steady_clock::time_point last_{};
};

} // namespace llum::io
