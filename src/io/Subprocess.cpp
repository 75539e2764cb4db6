#include "llum/io/Subprocess.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <system_error>

extern char** environ;

namespace llum::io {

namespace fs = std::filesystem;

namespace {

bool executable(const fs::path& p) {
    return !p.empty() && ::access(p.c_str(), X_OK) == 0 && !fs::is_directory(p);
}

void closeFd(int& fd) {
    if (fd >= 0)
        ::close(fd);
    fd = -1;
}

// Both ends of a pipe, close-on-exec (the child gets its end by dup2, which clears it).
void makePipe(int fds[2], const Subprocess::Spec& spec) {
    if (::pipe2(fds, O_CLOEXEC) != 0)
        throw IoError("cannot run " + spec.argv.front() + ": no pipe (" + std::strerror(errno) +
                      ")");
    if (spec.pipeBytes > 0)
        ::fcntl(fds[1], F_SETPIPE_SZ, spec.pipeBytes); // a hint: the default works too
}

void setNonBlocking(int fd) {
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
}

} // namespace

SpawnError::SpawnError(const std::string& program, int error)
    : Error("cannot run " + program + ": " + std::strerror(error)), error_(error) {}

fs::path helperProgram(const std::string& name, const char* env, const fs::path& installed,
                       const fs::path& built) {
    if (const char* given = std::getenv(env); given != nullptr && *given != '\0')
        return given;
    std::vector<fs::path> candidates;
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        candidates.push_back(self.parent_path() / name);
        candidates.push_back(self.parent_path().parent_path() / "libexec" / "llum" / name);
    }
    candidates.push_back(installed);
    candidates.push_back(built);
    for (const fs::path& c : candidates)
        if (executable(c))
            return c;
    return {};
}

Subprocess::Subprocess(const Spec& spec)
    : ownGroup_(spec.ownGroup), start_(std::chrono::steady_clock::now()) {
    int inPipe[2] = {-1, -1}, outPipe[2] = {-1, -1};
    auto closeAll = [&] {
        for (int* fd : {&inPipe[0], &inPipe[1], &outPipe[0], &outPipe[1]})
            closeFd(*fd);
    };
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    try {
        if (spec.in == Stream::Pipe) {
            makePipe(inPipe, spec);
            posix_spawn_file_actions_adddup2(&files, inPipe[0], STDIN_FILENO);
        } else {
            posix_spawn_file_actions_addopen(&files, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
        }
        if (spec.out == Stream::Pipe) {
            makePipe(outPipe, spec);
            posix_spawn_file_actions_adddup2(&files, outPipe[1], STDOUT_FILENO);
        } else {
            const bool file = spec.out == Stream::File;
            posix_spawn_file_actions_addopen(&files, STDOUT_FILENO,
                                             file ? spec.outFile.c_str() : "/dev/null",
                                             file ? O_WRONLY | O_CREAT | O_TRUNC : O_WRONLY, 0600);
        }
        const bool err = !spec.errFile.empty();
        posix_spawn_file_actions_addopen(&files, STDERR_FILENO,
                                         err ? spec.errFile.c_str() : "/dev/null",
                                         err ? O_WRONLY | O_CREAT | O_TRUNC : O_WRONLY, 0600);
    } catch (...) {
        posix_spawn_file_actions_destroy(&files);
        closeAll();
        throw;
    }
    std::vector<std::string> words = spec.argv;
    std::vector<char*> args;
    for (std::string& w : words)
        args.push_back(w.data());
    args.push_back(nullptr);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    if (spec.ownGroup) {
        posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
        posix_spawnattr_setpgroup(&attributes, 0);
    }
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, args[0], &files, &attributes, args.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    posix_spawnattr_destroy(&attributes);
    if (rc != 0) {
        closeAll();
        throw SpawnError(spec.argv.front(), rc);
    }
    pid_ = pid;
    if (spec.niceness > 0) // before it starts children of its own: they inherit it
        ::setpriority(PRIO_PROCESS, id_t(pid_), ::getpriority(PRIO_PROCESS, 0) + spec.niceness);
    closeFd(inPipe[0]); // the child's ends
    closeFd(outPipe[1]);
    in_ = inPipe[1];
    out_ = outPipe[0];
    if (spec.nonBlocking) {
        if (in_ >= 0)
            setNonBlocking(in_);
        if (out_ >= 0)
            setNonBlocking(out_);
    }
}

Subprocess::~Subprocess() {
    closeIn();
    closeOut();
    kill();
}

void Subprocess::closeIn() {
    closeFd(in_);
}

void Subprocess::closeOut() {
    closeFd(out_);
}

void Subprocess::reaped(int status) {
    ExitStatus e;
    if (WIFEXITED(status))
        e.code = WEXITSTATUS(status);
    else if (WIFSIGNALED(status))
        e.signal = WTERMSIG(status);
    exit_ = e;
}

std::optional<ExitStatus> Subprocess::poll() {
    if (exit_ || pid_ <= 0)
        return exit_;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_)
        reaped(status);
    return exit_;
}

ExitStatus Subprocess::wait() {
    if (exit_ || pid_ <= 0)
        return exit_.value_or(ExitStatus{});
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    reaped(status);
    return *exit_;
}

void Subprocess::kill() {
    if (pid_ <= 0 || exit_)
        return;
    if (ownGroup_)
        ::kill(-pid_, SIGKILL); // its children too (they are in its group)
    ::kill(pid_, SIGKILL);
    wait();
    exit_->killed = true;
}

std::optional<std::string> Subprocess::readAll(double seconds) {
    const auto deadline = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                       std::chrono::duration<double>(seconds));
    std::string in;
    char buf[1 << 16];
    bool timedOut = false;
    while (out_ >= 0) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        pollfd p{out_, POLLIN, 0};
        const int ready = left.count() > 0 ? ::poll(&p, 1, int(left.count())) : 0;
        if (ready < 0 && errno == EINTR)
            continue;
        if (ready == 0) {
            timedOut = true;
            break;
        }
        const ssize_t n = ::read(out_, buf, sizeof buf);
        if (n < 0 && (errno == EINTR || errno == EAGAIN))
            continue;
        if (n <= 0)
            break;
        in.append(buf, std::size_t(n));
    }
    closeOut();
    if (timedOut) {
        kill();
        return std::nullopt;
    }
    wait();
    return in;
}

double Subprocess::seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool readExact(int fd, void* data, std::size_t n, void (*waiting)()) {
    char* c = static_cast<char*>(data);
    while (n > 0) {
        if (waiting) {
            pollfd p{fd, POLLIN, 0};
            const int ready = ::poll(&p, 1, 100);
            if (ready < 0 && errno != EINTR)
                return false;
            if (ready <= 0) {
                waiting();
                continue;
            }
        }
        const ssize_t r = ::read(fd, c, n);
        if (r < 0 && (errno == EINTR || errno == EAGAIN))
            continue;
        if (r <= 0)
            return false;
        c += r;
        n -= std::size_t(r);
    }
    return true;
}

} // namespace llum::io
