// Every GL call of llum check runs in a forked child with its own EGL context (the parent
// never makes one, so forking is safe), and the parent waits with a time limit: a shader
// that loops forever or crashes the driver only costs its probe. The parent runs one thread:
// `llum check` itself, or a batch's `llum-student --check` worker (CheckWorker.h), never a
// thread of the batch.
#include "CheckInternal.h"

#include "llum/gl/Context.h"

#include "llum/core/Error.h"
#include "llum/io/AtomicFile.h"

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <thread>

namespace llum::check {

namespace fs = std::filesystem;

namespace {

constexpr int EXIT_SETUP = 3, EXIT_THROW = 4, EXIT_NO_CONTEXT = 5;
// Making a context and compiling is not the student's probe: it gets its own, longer limit,
// LLUM_CHECK_SETUP_TIMEOUT seconds where it is set (a sanitizer build on a loaded machine
// needs more: CI's ASan tier took over 30 s to compile a correct pair with two batches
// running).
int setupSeconds() {
    const char* text = std::getenv("LLUM_CHECK_SETUP_TIMEOUT");
    return text != nullptr ? std::max(1, std::atoi(text)) : 30;
}

void writeText(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

std::string seconds(double s) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", s);
    return b;
}

fs::path imagePath(const fs::path& dir, int i) {
    return dir / (std::to_string(i) + ".rgba");
}

// The images between the child and the parent: their bytes as they are, behind a header of
// their size (a PNG's compression and an atomic file's fsync cost more than the drawing of a
// 96 x 96 probe). Written beside and renamed, so the parent sees each whole or not at all.
void writeImage(const Image& image, const fs::path& path) {
    const fs::path part = path.string() + ".part";
    {
        std::ofstream out(part, std::ios::binary);
        out << image.width << ' ' << image.height << '\n';
        out.write(reinterpret_cast<const char*>(image.pixels.data()),
                  std::streamsize(image.pixels.size()));
        if (!out)
            throw IoError(part.string() + ": cannot write the image");
    }
    fs::rename(part, path);
}

Image readImage(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    int w = 0, h = 0;
    in >> w >> h;
    if (!in || in.get() != '\n' || w <= 0 || h <= 0 || w > 1 << 14 || h > 1 << 14)
        throw IoError(path.string() + ": not an image of llum check's children");
    Image image(w, h);
    in.read(reinterpret_cast<char*>(image.pixels.data()), std::streamsize(image.pixels.size()));
    if (in.gcount() != std::streamsize(image.pixels.size()))
        throw IoError(path.string() + ": the image is cut short");
    return image;
}

// What a child's end says when a limit of limitThisProcess ended it: a signal of the limit,
// llum's own "out of memory", or (a driver that dies where an allocation fails) a peak
// resident size of half the address space allowed or more. Empty otherwise.
std::string limitReason(int status, const std::string& said, const struct rusage& use,
                        std::uint64_t peakVirtual, int cpuSeconds) {
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)
        return "used more than " + std::to_string(cpuSeconds) + " s of CPU time (killed)";
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXFSZ)
        return "wrote a file over 256 MiB (killed)";
    const std::uint64_t limit = childMemoryLimit();
    const bool outOfMemory =
        said.find("bad_alloc") != std::string::npos ||
        said.find("out of memory") != std::string::npos ||
        (limit > 0 && !(WIFEXITED(status) && WEXITSTATUS(status) == 0) &&
         (std::uint64_t(use.ru_maxrss) * 1024 >= limit / 2 || peakVirtual >= limit / 4 * 3));
    return outOfMemory ? "ran out of memory (" + memoryText() + ")" : "";
}

// The address space a process has now (/proc/PID/statm), 0 when it cannot be read.
std::uint64_t virtualBytes(pid_t pid) {
    char path[64];
    std::snprintf(path, sizeof path, "/proc/%d/statm", int(pid));
    std::FILE* f = std::fopen(path, "r");
    if (!f)
        return 0;
    unsigned long long pages = 0;
    const int got = std::fscanf(f, "%llu", &pages);
    std::fclose(f);
    return got == 1 ? pages * std::uint64_t(sysconf(_SC_PAGESIZE)) : 0;
}

// A crash; under the memory cap, the likely cause said too (Mesa dereferences what an
// allocation it was refused returned: `uniform float ua[100000000]` is SIGSEGV at once).
std::string crashText(int sig) {
    std::string t = "the driver crashed (signal " + std::to_string(sig);
    if (childMemoryLimit() > 0 && (sig == SIGSEGV || sig == SIGBUS || sig == SIGABRT))
        t += "; under the " + memoryText() + " memory cap: perhaps an allocation it was refused";
    return t + ")";
}

[[noreturn]] void childMain(const ChildJob& job, int first, const fs::path& dir, int cpuSeconds) {
    signal(SIGINT, SIG_DFL); // the parent's handler only sets a flag
    signal(SIGTERM, SIG_DFL);
    limitThisProcess(cpuSeconds);
    std::optional<gl::HeadlessContext> context;
    try {
        context.emplace();
    } catch (const std::exception& e) {
        writeText(dir / "error.txt", e.what());
        _exit(EXIT_NO_CONTEXT);
    }
    try {
        if (job.setup) {
            const std::string error = job.setup();
            if (!error.empty()) {
                writeText(dir / "setup-error.txt", error);
                _exit(EXIT_SETUP);
            }
        }
        if (job.describe)
            writeText(dir / "description.txt", job.describe());
        writeText(dir / "ready", "");
        for (int i = first; i < job.count; ++i)
            writeImage(job.draw(i), imagePath(dir, i)); // whole or not at all
    } catch (const std::exception& e) {
        writeText(dir / "error.txt", e.what());
        _exit(EXIT_THROW);
    }
    _exit(0);
}

} // namespace

ChildOutcome runInChildren(const ChildJob& job, double timeoutSeconds) {
    using Clock = std::chrono::steady_clock;
    ChildOutcome out;
    out.images.resize(std::size_t(job.count));
    const TempDir temp("llum-check");
    const fs::path dir = temp.path();
    Budget* const budget = job.own ? nullptr : Budget::active();
    // A backstop for what the wall limits miss: llvmpipe's threads together, every image.
    const int cpuSeconds =
        job.own ? 0 : int(2.0 * (setupSeconds() + (job.count + 1) * timeoutSeconds)) + 10;
    int next = 0;
    bool first = true, setupTimedOut = false;
    int timeouts = 0;
    while (next < job.count || (first && job.count == 0)) {
        first = false;
        throwIfInterrupted();
        fs::remove(dir / "ready");
        std::fflush(nullptr); // nothing buffered is written twice
        const pid_t pid = fork();
        if (pid < 0)
            throw Error("llum check: cannot fork a child process");
        if (pid == 0)
            childMain(job, next, dir, cpuSeconds);
        int done = next, status = 0;
        bool killed = false;
        struct rusage use {};
        std::uint64_t peakVirtual = 0; // seen while it ran: a driver that dies of a failed
                                       // allocation says nothing of it
        auto last = Clock::now();
        bool ready = false;
        for (;;) {
            const pid_t w = wait4(pid, &status, WNOHANG, &use);
            while (done < job.count && fs::exists(imagePath(dir, done))) {
                ++done;
                last = Clock::now();
            }
            if (w == pid)
                break;
            peakVirtual = std::max(peakVirtual, virtualBytes(pid));
            if (!ready && fs::exists(dir / "ready")) {
                ready = true;
                last = Clock::now();
            }
            const double limit = ready ? timeoutSeconds : double(setupSeconds());
            if (std::chrono::duration<double>(Clock::now() - last).count() > limit) {
                kill(pid, SIGKILL);
                waitpid(pid, &status, 0);
                killed = true;
                break;
            }
            if (interruptedBy() != 0 || (budget && budget->left() <= 0)) {
                kill(pid, SIGKILL);
                waitpid(pid, &status, 0);
                throwIfInterrupted();
                throw BudgetExceeded(budget->seconds());
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        // A child that died of the terminal's Ctrl-C (its whole group gets SIGINT) is not the
        // student's crash: the parent stops too.
        throwIfInterrupted();
        while (done < job.count && fs::exists(imagePath(dir, done)))
            ++done;
        // A child can say ready, draw and die between two polls: look again once it is gone.
        ready = ready || done > next || fs::exists(dir / "ready");
        for (int i = next; i < done; ++i)
            out.images[std::size_t(i)].image = readImage(imagePath(dir, i));
        if (killed) {
            if (!ready) {
                setupTimedOut = true;
                out.setupError =
                    "took longer than " + std::to_string(setupSeconds()) + " s to compile";
                break;
            }
            if (done >= job.count) {
                // Killed after its last image, or while it described the program (a job of
                // no images: introspection, the program's reading): no image to mark.
                setupTimedOut = true;
                out.setupError = "timed out: no answer after " + seconds(timeoutSeconds) +
                                 " s (killed; an endless loop?)";
                break;
            }
            out.images[std::size_t(done)].status = ProbeStatus::Timeout;
            out.images[std::size_t(done)].reason =
                "timed out: no image after " + seconds(timeoutSeconds) + " s (killed)";
            next = done + 1;
            if (job.maxTimeouts > 0 && ++timeouts >= job.maxTimeouts) {
                for (int i = next; i < job.count; ++i) {
                    out.images[std::size_t(i)].status = ProbeStatus::Timeout;
                    out.images[std::size_t(i)].reason =
                        "not drawn: an earlier render of this program timed out";
                }
                next = job.count;
                break;
            }
            continue;
        }
        const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        if (code == 0) {
            next = job.count;
        } else if (code == EXIT_SETUP) {
            out.setupError = readWholeFile(dir / "setup-error.txt");
            break;
        } else if (code == EXIT_NO_CONTEXT) {
            throw GlError(readWholeFile(dir / "error.txt"));
        } else {
            const std::string said = code == EXIT_THROW ? readWholeFile(dir / "error.txt") : "";
            const std::string limited = limitReason(status, said, use, peakVirtual, cpuSeconds);
            const std::string why = !limited.empty()     ? limited
                                    : code == EXIT_THROW ? said
                                    : WIFSIGNALED(status)
                                        ? crashText(WTERMSIG(status))
                                        : "the child exited with status " + std::to_string(code);
            if (done >= job.count || !ready) {
                out.setupError = why;
                break;
            }
            out.images[std::size_t(done)].status = ProbeStatus::Crashed;
            out.images[std::size_t(done)].reason = why;
            next = done + 1;
        }
    }
    // A job stopped at its setup rendered nothing after it: no such image may say Pass.
    if (!out.setupError.empty())
        for (int i = next; i < job.count; ++i)
            if (ChildImage& c = out.images[std::size_t(i)]; c.image.width == 0) {
                c.status = setupTimedOut ? ProbeStatus::Timeout : ProbeStatus::Crashed;
                c.reason = out.setupError;
            }
    if (job.describe)
        out.description = readWholeFile(dir / "description.txt");
    return out;
}

} // namespace llum::check
