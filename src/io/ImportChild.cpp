// Assimp reads in a child process: the `llum-import` program (ImporterMain.cpp), started
// with posix_spawn, which sends the model back through a pipe.
//
// Why a child: Assimp 5.2 crashes (SIGSEGV in its post-processing) on some malformed files
// and never returns on others (the fuzzer found both). Why a program of its own and not a
// fork(): llum reads models while other threads run (`llum render` starts OpenGL beside the
// read; the viewer reads while Mesa's threads work), and a forked copy of such a process
// inherits whatever lock another thread held at that instant: the sanitizer build's child
// deadlocked in its allocator that way. An exec'd program starts with nothing held.
#include "Readers.h"
#include "llum/Error.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

extern char** environ;

namespace llum::io {

namespace fs = std::filesystem;

namespace {

// Changes with the layout below: a `llum-import` of another llum is told apart.
constexpr char ANSWER_TAG[] = "llum-import 2\n";
constexpr std::size_t TAG_SIZE = sizeof ANSWER_TAG - 1;

template <class T> void put(std::string& out, const std::vector<T>& v) {
    const std::uint64_t n = v.size();
    out.append(reinterpret_cast<const char*>(&n), sizeof n);
    if (!v.empty())
        out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

template <class T> bool take(const std::string& in, std::size_t& at, std::vector<T>& v) {
    std::uint64_t n = 0;
    if (in.size() - at < sizeof n)
        return false;
    std::memcpy(&n, in.data() + at, sizeof n);
    at += sizeof n;
    if (n > (in.size() - at) / sizeof(T))
        return false;
    v.resize(n);
    if (n > 0)
        std::memcpy(v.data(), in.data() + at, n * sizeof(T));
    at += n * sizeof(T);
    return true;
}

bool executable(const fs::path& p) {
    return !p.empty() && ::access(p.c_str(), X_OK) == 0 && !fs::is_directory(p);
}

/// The importer program: LLUM_IMPORTER if set; else beside the running program (llum's build
/// folder, or an installed bin/ with libexec/llum/ beside it); else where `cmake --install`
/// puts it; else this build's own. Empty when none is there.
fs::path importerProgram() {
    if (const char* env = std::getenv("LLUM_IMPORTER"); env != nullptr && *env != '\0')
        return env; // used as given: a wrong path is an error that names it
    std::vector<fs::path> candidates;
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        candidates.push_back(self.parent_path() / "llum-import");
        candidates.push_back(self.parent_path().parent_path() / "libexec" / "llum" / "llum-import");
    }
    candidates.emplace_back(LLUM_IMPORTER_INSTALLED);
    candidates.emplace_back(LLUM_IMPORTER_BUILT);
    for (const fs::path& c : candidates)
        if (executable(c))
            return c;
    return {};
}

/// Starts `program FILE` with its standard output into `outFd`; the child's pid.
pid_t startImporter(const fs::path& program, const fs::path& file, int outFd) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, outFd, STDOUT_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    const std::string programText = program.string(), fileText = file.string();
    char* argv[] = {const_cast<char*>(programText.c_str()), const_cast<char*>(fileText.c_str()),
                    nullptr};
    pid_t pid = -1;
    const int err = posix_spawn(&pid, programText.c_str(), &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    if (err != 0)
        throw ParseError(file.string() + ": cannot import: cannot start the importer " +
                         programText + " (" + std::strerror(err) + ")");
    return pid;
}

int importSeconds() {
    const char* text = std::getenv("LLUM_IMPORT_TIMEOUT");
    return text != nullptr ? std::max(1, std::atoi(text)) : 300;
}

/// Everything the child writes until it closes the pipe, or nullopt when `seconds` pass
/// first (the child is then killed). Reaps the child into `status`.
std::optional<std::string> collect(pid_t child, int fd, int seconds, int& status) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
    std::string in;
    char buf[1 << 16];
    bool timedOut = false;
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        pollfd p{fd, POLLIN, 0};
        const int ready = left.count() > 0 ? ::poll(&p, 1, int(left.count())) : 0;
        if (ready < 0 && errno == EINTR)
            continue;
        if (ready == 0) {
            timedOut = true;
            ::kill(child, SIGKILL);
            break;
        }
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            break;
        in.append(buf, std::size_t(n));
    }
    while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    if (timedOut)
        return std::nullopt;
    return in;
}

ImportedModel decode(const std::string& name, const std::string& in) {
    if (in.size() >= TAG_SIZE + 1 && in.compare(0, TAG_SIZE, ANSWER_TAG) == 0 &&
        in[TAG_SIZE] == 'E')
        throw ParseError(in.substr(TAG_SIZE + 1));
    const auto truncated = [&name] {
        return ParseError(name + ": cannot import: a truncated answer from the importer");
    };
    if (in.size() < TAG_SIZE + 3 || in.compare(0, TAG_SIZE, ANSWER_TAG) != 0 || in[TAG_SIZE] != 'M')
        throw truncated();
    ImportedModel m;
    m.hasFileNormals = in[TAG_SIZE + 1] != 0;
    m.hasFileMaterials = in[TAG_SIZE + 2] != 0;
    std::size_t at = TAG_SIZE + 3;
    if (!take(in, at, m.mesh.positions) || !take(in, at, m.mesh.normals) ||
        !take(in, at, m.mesh.ambient) || !take(in, at, m.mesh.diffuse) ||
        !take(in, at, m.mesh.specular) || !take(in, at, m.mesh.shininess) ||
        !take(in, at, m.mesh.indices) || !take(in, at, m.mesh.positionIds))
        throw truncated();
    std::vector<char> notes;
    if (!take(in, at, notes) || notes.size() < 1)
        throw truncated();
    m.hasVertexColors = notes[0] != 0;
    for (std::size_t i = 1; i < notes.size();) {
        const auto end = std::find(notes.begin() + std::ptrdiff_t(i), notes.end(), '\n');
        m.notes.emplace_back(notes.begin() + std::ptrdiff_t(i), end);
        i = std::size_t(end - notes.begin()) + 1;
    }
    return m;
}

} // namespace

bool writeAll(int fd, const std::string& data) {
    for (std::size_t done = 0; done < data.size();) {
        const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        done += std::size_t(n);
    }
    return true;
}

std::string importAnswer(const fs::path& path) {
    std::string out = ANSWER_TAG;
    try {
        const ImportedModel m = readWithAssimpInProcess(path);
        out += 'M';
        out += char(m.hasFileNormals);
        out += char(m.hasFileMaterials);
        put(out, m.mesh.positions);
        put(out, m.mesh.normals);
        put(out, m.mesh.ambient);
        put(out, m.mesh.diffuse);
        put(out, m.mesh.specular);
        put(out, m.mesh.shininess);
        put(out, m.mesh.indices);
        put(out, m.mesh.positionIds);
        // The colour flag, then the notes, one a line (a note is one line).
        std::vector<char> notes(1, char(m.hasVertexColors));
        for (const std::string& note : m.notes) {
            notes.insert(notes.end(), note.begin(), note.end());
            notes.push_back('\n');
        }
        put(out, notes);
    } catch (const std::exception& e) {
        out.resize(TAG_SIZE);
        out += 'E';
        out += e.what();
    }
    return out;
}

ImportedModel readWithAssimp(const fs::path& path) {
    const std::string name = path.string();
    const fs::path program = importerProgram();
    if (program.empty())
        return readWithAssimpInProcess(path); // no llum-import installed: no isolation
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
        throw ParseError(name + ": cannot import: no pipe to the importer (" +
                         std::strerror(errno) + ")");
    pid_t child = -1;
    try {
        child = startImporter(program, path, fds[1]);
    } catch (...) {
        ::close(fds[0]);
        ::close(fds[1]);
        throw;
    }
    ::close(fds[1]);
    // A file that sends Assimp into an endless loop must not stop llum: the child gets
    // LLUM_IMPORT_TIMEOUT seconds (default 300).
    const int seconds = importSeconds();
    int status = 0;
    const std::optional<std::string> answer = collect(child, fds[0], seconds, status);
    ::close(fds[0]);
    if (!answer)
        throw ParseError(name + ": cannot import: the importer (Assimp) took more than " +
                         std::to_string(seconds) + " s (LLUM_IMPORT_TIMEOUT)");
    if (WIFSIGNALED(status))
        throw ParseError(name + ": cannot import: the importer (Assimp) crashed on this file (" +
                         strsignal(WTERMSIG(status)) + "); the file is malformed");
    if (answer->empty())
        throw ParseError(name + ": cannot import: the importer " + program.string() +
                         " stopped without an answer (exit status " +
                         std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
    return decode(name, *answer);
}

} // namespace llum::io
