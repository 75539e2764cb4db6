// The student's program outside llum check's probes: on the caller's context for the
// viewer's "yours" view, and tried once first in a child process (`llum-student --trial`): a
// loop or a driver crash there costs only the child.
#include "llum/check/StudentProgram.h"
#include "llum/io/AtomicFile.h"

#include "CheckInternal.h"
#include "StudentHelper.h"
#include "llum/gl/Context.h"

#include "llum/check/StudentServer.h"
#include "llum/core/Error.h"
#include "llum/io/CpuTime.h"
#include "llum/io/Subprocess.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

namespace llum::check {

namespace fs = std::filesystem;

namespace {

// A shader is text: a file that is empty, bigger than any shader or binary is refused with one
// line naming it (a teacher's batch gets an error row for it); one that is not UTF-8 is read
// as Latin-1.
constexpr std::uintmax_t MAX_SHADER_BYTES = 1 << 20;

bool isUtf8(const std::string& text) {
    for (std::size_t i = 0; i < text.size();) {
        const auto c = static_cast<unsigned char>(text[i]);
        const int n = c < 0x80         ? 1
                      : (c >> 5) == 6  ? 2
                      : (c >> 4) == 14 ? 3
                      : (c >> 3) == 30 ? 4
                                       : 0;
        bool ok = n > 0 && i + std::size_t(n) <= text.size();
        for (int k = 1; ok && k < n; ++k)
            ok = (static_cast<unsigned char>(text[i + std::size_t(k)]) >> 6) == 2;
        if (!ok)
            return false;
        i += std::size_t(n);
    }
    return true;
}

// A shader that is not UTF-8 was saved as Latin-1 (ISO 8859-1: what editors on Windows write
// a Catalan comment's `à` and `l·l` in): every byte is the character of that number.
std::string latin1ToUtf8(const std::string& text) {
    std::string out;
    out.reserve(text.size() + text.size() / 8);
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (c < 0x80) {
            out += ch;
        } else {
            out += static_cast<char>(0xC0 | (c >> 6));
            out += static_cast<char>(0x80 | (c & 0x3F));
        }
    }
    return out;
}

} // namespace

std::string readShaderFile(const fs::path& p, bool followSymlinks) {
    const std::string name = printable(p.string(), false);
    // Not following a link and never blocking (a FIFO would wait for a writer forever).
    const int fd = ::open(p.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY |
                                         (followSymlinks ? 0 : O_NOFOLLOW));
    if (fd < 0) {
        const int e = errno;
        struct stat l {};
        if (!followSymlinks && (e == ELOOP || e == EMLINK) && ::lstat(p.c_str(), &l) == 0 &&
            S_ISLNK(l.st_mode))
            throw IoError(name + ": a symbolic link: not followed (--follow-symlinks to allow)");
        throw IoError("cannot read " + name + ": " + std::strerror(e));
    }
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0)
        throw IoError("cannot read " + name + ": " + std::strerror(errno));
    if (S_ISDIR(st.st_mode))
        throw IoError("cannot read " + name + ": a folder, not a shader");
    if (!S_ISREG(st.st_mode))
        throw IoError(name + ": not a regular file (" +
                      (S_ISFIFO(st.st_mode)   ? "a FIFO"
                       : S_ISCHR(st.st_mode)  ? "a character device"
                       : S_ISBLK(st.st_mode)  ? "a block device"
                       : S_ISSOCK(st.st_mode) ? "a socket"
                                              : "a special file") +
                      "): not read");
    if (std::uintmax_t(st.st_size) > MAX_SHADER_BYTES)
        throw IoError(name + ": " + std::to_string(st.st_size) +
                      " bytes: too big for a shader (at most " + std::to_string(MAX_SHADER_BYTES) +
                      ")");
    ::fcntl(fd, F_SETFL, 0); // a regular file: blocking reads from here on
    std::string text(MAX_SHADER_BYTES + 1, '\0');
    std::size_t got = 0;
    while (got < text.size()) {
        const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            throw IoError("cannot read " + name + ": " + std::strerror(errno));
        if (n == 0)
            break;
        got += std::size_t(n);
    }
    if (got > MAX_SHADER_BYTES)
        throw IoError(name + ": more than " + std::to_string(MAX_SHADER_BYTES) +
                      " bytes: too big for a shader (it grew while read)");
    text.resize(got);
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
        throw IoError(name + ": empty: no shader in it");
    if (const auto nul = text.find('\0'); nul != std::string::npos)
        throw IoError(name + ": byte " + std::to_string(nul) +
                      " is 0: a binary file, not a shader");
    return isUtf8(text) ? text : latin1ToUtf8(text);
}

namespace {

// The source line `line` (from 1) of `text`, or empty.
std::string sourceLine(const std::string& text, int line) {
    std::istringstream in(text);
    std::string l;
    for (int n = 1; std::getline(in, l); ++n)
        if (n == line)
            return l;
    return "";
}

} // namespace

ShaderPair readShaderPair(const fs::path& vertexFile, const fs::path& fragmentFile) {
    ShaderPair p{vertexFile.string(), readShaderFile(vertexFile), fragmentFile.string(),
                 readShaderFile(fragmentFile)};
    if (std::string swapped = swappedPairMessage(p); !swapped.empty())
        throw IoError(swapped);
    if (!writesPosition(p.vertexText))
        throw IoError(p.vertexName +
                      ": never writes gl_Position: not a vertex shader (the pair the wrong way "
                      "round?)");
    return p;
}

std::string compileErrorSummary(const std::string& error, const ShaderPair& pair) {
    const std::size_t cut = error.find("\n--- ");
    std::istringstream in(cut == std::string::npos ? error : error.substr(0, cut));
    std::string out, line;
    for (int lines = 0; std::getline(in, line); ++lines) {
        if (lines == 200) {
            out += "...\n";
            break;
        }
        out += line + "\n";
        // FILE:LINE: or FILE:LINE:COL: (a scan, not a regex: a line can be a megabyte)
        const std::size_t colon = line.find(':');
        if (colon == 0 || colon == std::string::npos)
            continue;
        std::size_t d = colon + 1;
        while (d < line.size() && std::isdigit(static_cast<unsigned char>(line[d])))
            ++d;
        if (d == colon + 1 || d - colon > 9 || d >= line.size() || line[d] != ':')
            continue;
        const std::string file = line.substr(0, colon),
                          digits = line.substr(colon + 1, d - colon - 1);
        const bool vertex = file.size() >= pair.vertexName.size() &&
                            file.compare(file.size() - pair.vertexName.size(),
                                         pair.vertexName.size(), pair.vertexName) == 0;
        const bool fragment = file.size() >= pair.fragmentName.size() &&
                              file.compare(file.size() - pair.fragmentName.size(),
                                           pair.fragmentName.size(), pair.fragmentName) == 0;
        if (!vertex && !fragment)
            continue;
        const int n = std::stoi(digits);
        const std::string text = sourceLine(fragment ? pair.fragmentText : pair.vertexText, n);
        char number[16];
        std::snprintf(number, sizeof number, "%6d | ", n);
        out += number + text + "\n";
    }
    while (!out.empty() && out.back() == '\n')
        out.pop_back();
    return out;
}

struct StudentProgram::Impl {
    StudentRenderer renderer;
    Interface roles;
    LightSpace space = LightSpace::World;
};

StudentProgram::StudentProgram(const ShaderPair& pair, const CheckOptions& options)
    : impl_(new Impl{StudentRenderer(ProgramSource{{{pair.vertexName, pair.vertexText}},
                                                   {{pair.fragmentName, pair.fragmentText}}},
                                     StudentRenderer::Culling::Exact),
                     {},
                     options.lightSpace}) {
    impl_->roles =
        mapInterface(impl_->renderer.attributes(), impl_->renderer.uniforms(), options.names);
    mapByUse(impl_->roles, pair.vertexText, pair.fragmentText);
    assignValues(impl_->roles, impl_->renderer.uniforms(), options.set);
    chooseSwitches(impl_->roles, pair.vertexText, pair.fragmentText);
    impl_->space = lightSpaceFor(impl_->roles, options);
}

StudentProgram::~StudentProgram() = default;

const Interface& StudentProgram::interface() const {
    return impl_->roles;
}

LightSpace StudentProgram::lightSpace() const {
    return impl_->space;
}

Image StudentProgram::render(const Scene& scene, std::uint64_t geometryVersion) {
    return impl_->renderer.render(scene, impl_->roles, impl_->space, geometryVersion);
}

std::size_t StudentProgram::drawnTriangles() const {
    return impl_->renderer.drawnTriangles();
}

std::vector<std::pair<std::string, Scene>> probeScenes(int size) {
    std::vector<std::pair<std::string, Scene>> out;
    for (Probe& p : makeProbes(size))
        out.emplace_back(p.id, std::move(p.scene));
    return out;
}

std::string trialRenderHere(const ShaderPair& pair, const CheckOptions& options, int size) {
    try {
        gl::HeadlessContext context;
        StudentProgram program(pair, options);
        program.render(makeProbes(size).front().scene);
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

PairCopy copyPair(const std::string& prefix, const ShaderPair& pair) {
    PairCopy c;
    c.dir = makeTempDir(prefix);
    c.vertex = c.dir / ("v-" + fs::path(pair.vertexName).filename().string());
    c.fragment = c.dir / ("f-" + fs::path(pair.fragmentName).filename().string());
    std::ofstream(c.vertex, std::ios::binary) << pair.vertexText;
    std::ofstream(c.fragment, std::ios::binary) << pair.fragmentText;
    return c;
}

TrialRender::TrialRender(const ShaderPair& pair, const CheckOptions& options, int size) {
    const StudentFiles files = writeStudentFiles("llum-trial", pair, options);
    dir_ = files.dir;
    io::Subprocess::Spec spec;
    spec.argv = studentArguments("--trial", std::to_string(size), files);
    spec.errFile = dir_ / "err.txt";
    try {
        process_ = std::make_unique<io::Subprocess>(spec);
    } catch (...) {
        std::error_code ec;
        fs::remove_all(dir_, ec);
        throw;
    }
}

TrialRender::~TrialRender() {
    process_.reset();
    std::error_code ec;
    fs::remove_all(dir_, ec);
}

TrialRender::State TrialRender::poll(double timeoutSeconds) {
    if (state_ != State::Running)
        return state_;
    if (const std::optional<io::ExitStatus> exit = process_->poll()) {
        state_ = exit->status() == 0 ? State::Rendered : State::Failed;
        if (state_ == State::Failed) {
            std::string why = readWholeFile(dir_ / "err.txt");
            while (!why.empty() && why.back() == '\n')
                why.pop_back();
            if (const auto cut = why.find('\n'); cut != std::string::npos)
                why.resize(cut);
            error_ = exit->signal != 0
                         ? "the driver crashed (signal " + std::to_string(exit->signal) + ")"
                     : why.empty()
                         ? "the trial render exited with status " + std::to_string(exit->code)
                         : why;
        }
        return state_;
    }
    // CPU time, as StudentServer::receive counts it: a loaded machine does not time a good
    // pair out; the clock only stops one that waits.
    const bool waited = process_->seconds() > STUDENT_WALL_SECONDS;
    if (waited || io::cpuSeconds(process_->pid()) > timeoutSeconds) {
        process_->kill();
        state_ = State::TimedOut;
        char text[128];
        if (waited)
            std::snprintf(text, sizeof text,
                          "timed out: no image after %g s (the program draws nothing)",
                          STUDENT_WALL_SECONDS);
        else
            std::snprintf(text, sizeof text,
                          "timed out: no image after %g s of CPU time (an endless loop?)",
                          timeoutSeconds);
        error_ = text;
    }
    return state_;
}

double TrialRender::seconds() const {
    return process_->seconds();
}

} // namespace llum::check
