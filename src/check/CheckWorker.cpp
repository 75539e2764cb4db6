// A batch's checks in `llum-student --check` processes: the worker's loop and the batch's end
// of it (CheckWorker.h gives the protocol).
#include "CheckWorker.h"

#include "BatchTrace.h"
#include "CheckInternal.h"
#include "StudentHelper.h"

#include "llum/core/Error.h"
#include "llum/io/AtomicFile.h"

#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>

namespace llum::check {

namespace fs = std::filesystem;

namespace {

// What a request may hold: a malformed one ends the worker instead of allocating wildly.
constexpr std::uint64_t MAX_STRING = std::uint64_t(1) << 30;

void putString(std::string& out, const std::string& s) {
    const std::uint64_t n = s.size();
    out.append(reinterpret_cast<const char*>(&n), sizeof n);
    out += s;
}

template <class T> void putValue(std::string& out, const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

using io::readExact; // llum/io/Subprocess.h

bool readString(int fd, std::string& s, void (*waiting)() = nullptr) {
    std::uint64_t n = 0;
    if (!readExact(fd, &n, sizeof n, waiting) || n > MAX_STRING)
        return false;
    s.resize(std::size_t(n));
    return readExact(fd, s.data(), s.size(), waiting);
}

CheckWorker::Answer checkHere(const fs::path& vertex, const fs::path& fragment,
                              const CheckOptions& options, double budgetSeconds) {
    using Answer = CheckWorker::Answer;
    try {
        const Budget budget(budgetSeconds);
        const CheckReport report = checkShaders(vertex, fragment, options);
        // The student's page shows the trace at each failing probe's worst pixel.
        traceWorstPixels(vertex, fragment, options, report);
        return {Answer::Report, "", formatJson(report)};
    } catch (const BudgetExceeded& e) {
        return {Answer::Budget, e.what(), ""};
    } catch (const IoError& e) {
        return {Answer::Io, e.what(), ""};
    } catch (const std::exception& e) {
        return {Answer::Error, e.what(), ""};
    } catch (...) {
        return {Answer::Unknown, "", ""};
    }
}

} // namespace

int serveChecks(int in, int out) {
    for (;;) {
        std::string vertex, fragment, outDir, exerciseFile, json;
        if (!readString(in, vertex))
            return 0; // the input ended between requests
        double budgetSeconds = 0;
        if (!readString(in, fragment) || !readString(in, outDir) || !readString(in, exerciseFile) ||
            !readString(in, json) || !readExact(in, &budgetSeconds, sizeof budgetSeconds)) {
            std::fprintf(stderr, "llum-student --check: a request ended early\n");
            return 1;
        }
        CheckOptions options = studentOptionsFromJson(json, "a request");
        options.outDir = outDir;
        options.exercise.file = exerciseFile;
        const CheckWorker::Answer a = checkHere(vertex, fragment, options, budgetSeconds);
        std::string answer;
        putValue(answer, std::uint32_t(a.kind));
        putString(answer, a.message);
        putString(answer, a.report);
        if (writeAll(out, answer) != 0)
            return 1;
    }
}

CheckWorker::CheckWorker() = default;
CheckWorker::~CheckWorker() = default;

CheckWorker::Answer CheckWorker::check(const fs::path& vertex, const fs::path& fragment,
                                       const CheckOptions& options, double budgetSeconds) {
    throwIfInterrupted();
    if (!process_) {
        temp_ = std::make_unique<TempDir>("llum-worker");
        // A write to a worker that died must be an error here, not the end of the batch.
        ::signal(SIGPIPE, SIG_IGN);
        io::Subprocess::Spec spec;
        spec.argv = {studentProgram().string(), "--check", temp_->path().string()};
        spec.in = io::Subprocess::Stream::Pipe;
        spec.out = io::Subprocess::Stream::Pipe;
        spec.errFile = temp_->path() / "stderr.txt";
        process_ = std::make_unique<io::Subprocess>(spec);
    }
    std::string request;
    putString(request, vertex.string());
    putString(request, fragment.string());
    putString(request, options.outDir.string());
    putString(request, options.exercise.file);
    putString(request, studentOptionsJson(options));
    putValue(request, budgetSeconds);
    if (writeAll(process_->in(), request) != 0)
        return ended();
    Answer a;
    std::uint32_t kind = 0;
    // Interrupted meanwhile: the worker and its children are killed, and Interrupted thrown.
    auto waiting = [] {
        if (interruptedBy() != 0)
            throw Interrupted(interruptedBy());
    };
    try {
        if (!readExact(process_->out(), &kind, sizeof kind, waiting) ||
            kind > std::uint32_t(Answer::Unknown) ||
            !readString(process_->out(), a.message, waiting) ||
            !readString(process_->out(), a.report, waiting))
            return ended();
    } catch (const Interrupted&) {
        process_.reset();
        throw;
    }
    a.kind = Answer::Kind(kind);
    return a;
}

CheckWorker::Answer CheckWorker::ended() {
    // It closed its end (or wrote nonsense): its exit status, killed if none comes soon.
    std::optional<io::ExitStatus> status;
    for (int i = 0; i < 100 && !(status = process_->poll()); ++i)
        ::usleep(20000);
    if (!status) {
        process_->kill();
        status = process_->poll();
    }
    const io::ExitStatus e = status.value_or(io::ExitStatus{});
    std::string said = readWholeFile(temp_->path() / "stderr.txt");
    while (!said.empty() && said.back() == '\n')
        said.pop_back();
    if (const std::size_t at = said.rfind('\n'); at != std::string::npos)
        said = said.substr(at + 1); // its last line
    process_.reset();
    temp_.reset(); // the next check starts a fresh worker in a fresh folder
    Answer a;
    a.kind = Answer::Ended;
    a.message = "the check's process ended without an answer (" +
                (e.signal != 0 ? "signal " + std::to_string(e.signal)
                               : "exit status " + std::to_string(e.code)) +
                (said.empty() ? "" : ": " + said) + ")";
    return a;
}

} // namespace llum::check
