#include "llum/io/Watchdog.h"

#include <chrono>
#include <cstdio>
#include <unistd.h>

namespace llum::io {

std::string Watchdog::message(double seconds, const std::string& what) {
    return what + " took longer than " + std::to_string(int(seconds + 0.5)) +
           " s (--budget; an endless loop in the shader?); stopped";
}

Watchdog::Watchdog(double seconds, std::string what) {
    if (seconds <= 0.0)
        return;
    thread_ = std::thread([this, seconds, what = std::move(what)] {
        std::unique_lock<std::mutex> lock(mutex_);
        if (done_.wait_for(lock, std::chrono::duration<double>(seconds),
                           [this] { return finished_; }))
            return;
        const std::string line = "llum: error: " + message(seconds, what) + "\n";
        // write(2), not stdio: the main thread may hold stderr's lock inside the driver.
        [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, line.data(), line.size());
        ::_exit(1);
    });
}

Watchdog::~Watchdog() {
    if (!thread_.joinable())
        return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        finished_ = true;
    }
    done_.notify_one();
    thread_.join();
}

} // namespace llum::io
