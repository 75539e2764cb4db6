#include "llum/io/Progress.h"

#include <unistd.h>

#include <cstdio>

namespace llum::io {

Progress::Progress(bool quiet) : on_(!quiet && ::isatty(STDERR_FILENO) == 1) {}

Progress::~Progress() {
    clear();
}

void Progress::show(const std::string& line) {
    if (!on_)
        return;
    std::string out = "\r" + line;
    if (line.size() < shown_)
        out += std::string(shown_ - line.size(), ' ') + "\r" + line;
    shown_ = line.size();
    std::fputs(out.c_str(), out_);
    std::fflush(out_);
}

void Progress::stage(const std::string& what) {
    stage_ = what;
    show("llum: " + what + "...");
}

void Progress::count(const std::string& what, int done, int total) {
    const auto now = std::chrono::steady_clock::now();
    if (done < total && now - last_ < std::chrono::milliseconds(100))
        return;
    last_ = now;
    show("llum: " + stage_ + ": " + what + " " + std::to_string(done) + "/" +
         std::to_string(total));
}

void Progress::clear() {
    if (!on_ || shown_ == 0)
        return;
    std::fputs(("\r" + std::string(shown_, ' ') + "\r").c_str(), out_);
    std::fflush(out_);
    shown_ = 0;
}

} // namespace llum::io
